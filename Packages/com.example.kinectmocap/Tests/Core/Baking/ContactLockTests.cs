// The contact lock's slack on hand-made foot tracks: a still foot is held on one spot whatever its
// noise, a foot that drifts farther than the slack is followed with the correction never above it.
using System;
using System.Numerics;
using NUnit.Framework;

namespace KinectMocap.Tests
{
    public sealed class ContactLockTests
    {
        private const int Frames = 40;
        private const int Blend = 3;

        /// <summary>Poses whose left Foot bone is at (x[i], rest height, z[i]) and whose right foot is held
        /// 0.5 m up (out of contact, above the height at which a free foot is held back).</summary>
        private static (HumanoidPose[] Poses, RetargetSolver Solver) Track(Func<int, Vector2> ankle)
        {
            var solver = new RetargetSolver(Mannequin.Create());
            var poses = new HumanoidPose[Frames];
            for (int i = 0; i < Frames; i++)
            {
                var p = poses[i] = new HumanoidPose { IsValid = true };
                var a = ankle(i);
                p.WorldPositions[(int)HumanBone.LeftFoot] = new Vector3(a.X, solver.RestHeightAboveFloor(HumanBone.LeftFoot), a.Y);
                foreach (var bone in new[] { HumanBone.RightFoot, HumanBone.RightToes })
                    p.WorldPositions[(int)bone] = new Vector3(0.3f, 0.5f, 0f);
            }
            return (poses, solver);
        }

        private static Vector2 Ankle(HumanoidPose pose)
        {
            var p = pose.WorldPositions[(int)HumanBone.LeftFoot];
            return new Vector2(p.X, p.Z);
        }

        private static bool[][] LeftPlantedThroughout()
        {
            var left = new bool[Frames];
            for (int i = 0; i < Frames; i++)
                left[i] = true;
            return new[] { left, new bool[Frames] };
        }

        [Test]
        public void StillFoot_WithNoiseInsideTheSlack_IsHeldOnOneSpot()
        {
            var random = new Random(7);
            // ±8 mm of noise on a foot that does not move.
            var (poses, solver) = Track(_ => new Vector2((float)(random.NextDouble() - 0.5) * 0.016f, (float)(random.NextDouble() - 0.5) * 0.016f));
            ContactLock.Apply(poses, LeftPlantedThroughout(), solver, Blend, 0.03f);
            // Past the blend-in and before the blend-out the lock's weight is 1: the ankle stands still.
            var spot = Ankle(poses[Blend]);
            for (int i = Blend; i < Frames - Blend; i++)
                Assert.That(Vector2.Distance(Ankle(poses[i]), spot), Is.LessThan(1e-5f), $"frame {i}");
        }

        [Test]
        public void DriftingFoot_IsFollowed_TheCorrectionNeverAboveTheSlack()
        {
            // A foot that slides 10 cm through its contact (a pivot, or the sensor's slow drift).
            Func<int, Vector2> drift = i => new Vector2(0.1f * i / (Frames - 1), 0f);
            var (held, solver) = Track(drift);
            ContactLock.Apply(held, LeftPlantedThroughout(), solver, Blend, 0.03f);
            var (oneSpot, _) = Track(drift);
            ContactLock.Apply(oneSpot, LeftPlantedThroughout(), solver, Blend);
            float most = 0f, mostOneSpot = 0f;
            for (int i = 0; i < Frames; i++)
            {
                most = MathF.Max(most, Vector2.Distance(Ankle(held[i]), drift(i)));
                mostOneSpot = MathF.Max(mostOneSpot, Vector2.Distance(Ankle(oneSpot[i]), drift(i)));
            }
            Assert.That(most, Is.LessThanOrEqualTo(0.03f + 1e-5f), "largest correction with a 3 cm slack, m");
            Assert.That(most, Is.GreaterThan(0.02f), "the lock still pulls the foot back towards its spot");
            // Without a slack the foot is held on the contact's mean: up to ~5 cm from where it was solved.
            Assert.That(mostOneSpot, Is.GreaterThan(0.04f), "largest correction holding one spot, m");
        }

        [TestCase(0f)]
        [TestCase(-0.01f)]
        [TestCase(float.NaN)]
        public void BadSlack_IsRefused(float slack)
        {
            var (poses, solver) = Track(_ => Vector2.Zero);
            Assert.Throws<ArgumentOutOfRangeException>(() => ContactLock.Apply(poses, LeftPlantedThroughout(), solver, Blend, slack));
        }
    }
}
