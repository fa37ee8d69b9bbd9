// The bake's compact pose storage gives back the pose the solver wrote, bone for bone, and the consuming
// solve (the CLI's, which drops the take and streams the resampler) solves the same poses as Solve.
using System.Numerics;
using NUnit.Framework;

namespace KinectMocap.Tests
{
    public sealed class PoseStoreTests
    {
        [Test]
        public void StoredPose_ComesBackEqual_InEveryBone()
        {
            var performer = TestAvatars.Build(TestAvatars.Proportions.Scaled(0.95f), seed: 3);
            var take = SmoothTake.Make(performer, 90, seed: 4, noise: 0.01f);
            // A frame without a body: the solver holds, then eases to rest.
            take.Frames[40].Clear();
            take.Frames[40].Timestamp = (take.Frames[39].Timestamp + take.Frames[41].Timestamp) / 2;
            var solver = new RetargetSolver(Mannequin.Create(), new RetargetOptions());
            var store = new PoseStore(solver.SolvedBones, take.Frames.Count);
            var none = new Body();
            var solved = new HumanoidPose[take.Frames.Count];
            for (int i = 0; i < take.Frames.Count; i++)
            {
                var frame = take.Frames[i];
                solver.FloorPlane = frame.FloorPlane;
                solver.Solve(frame.BodyCount > 0 ? frame.Bodies[0] : none, frame.Timestamp, solved[i] = new HumanoidPose());
                store.Set(i, solved[i]);
            }
            Assert.That(solver.SolvedBones.Count, Is.LessThan(HumanBones.Count), "the store keeps a subset of the bones");
            for (int i = 0; i < solved.Length; i++)
            {
                var back = new HumanoidPose();
                store.Get(i, back);
                Assert.That(Differs(solved[i], back), Is.Null, $"frame {i}");
            }
        }

        [Test]
        public void SolveConsuming_SolvesTheSamePoses_AndEmptiesTheTake()
        {
            var performer = TestAvatars.Build(TestAvatars.Proportions.Scaled(1.05f), seed: 7);
            var take = SmoothTake.Make(performer, 300, seed: 2, noise: 0.01f);
            // Dropped frames, so the resampler runs (frame by frame on the consuming path).
            foreach (int i in new[] { 250, 140, 139, 60 })
                take.Frames.RemoveAt(i);
            var copy = new BodyRecording(take.JointSet, take.NominalRate, take.SourceName);
            foreach (var frame in take.Frames)
                copy.Frames.Add(frame.Clone());
            var settings = new BakeSettings();
            var expected = ClipBaker.Solve(take, Mannequin.Create(), settings);
            var actual = ClipBaker.SolveConsuming(copy, Mannequin.Create(), settings);

            Assert.That(expected.DroppedFrames, Is.EqualTo(4));
            Assert.That(copy.Frames.Count, Is.EqualTo(0), "the consumed take's frames");
            Assert.That(actual.SolvedInput.Frames.Count, Is.EqualTo(0), "the consuming solve keeps no solved frames");
            Assert.That(actual.InputFrames, Is.EqualTo(take.Frames.Count));
            Assert.That(actual.FrameCount, Is.EqualTo(expected.FrameCount));
            Assert.That(actual.Times, Is.EqualTo(expected.Times));
            var a = new HumanoidPose();
            for (int i = 0; i < expected.FrameCount; i++)
            {
                actual.GetPose(i, a);
                Assert.That(Differs(expected.Poses[i], a), Is.Null, $"frame {i}");
            }
        }

        /// <summary>The consuming solve's own pick, smoother entry point and reused Body against Solve's held
        /// Body objects, on the filter paths other than the default: the live filter run forwards (ZeroLag off),
        /// no filter, and confidences that are not their states' defaults (stored, not recomputed).</summary>
        [TestCase(BodyFilterPreset.Default, false, false)]
        [TestCase(BodyFilterPreset.None, true, false)]
        [TestCase(BodyFilterPreset.Default, true, true)]
        public void SolveConsuming_SolvesTheSamePoses_OnEveryFilterPath(BodyFilterPreset filter, bool zeroLag, bool oddConfidences)
        {
            var performer = TestAvatars.Build(TestAvatars.Proportions.Scaled(0.98f), seed: 11);
            var take = SmoothTake.Make(performer, 240, seed: 5, noise: 0.01f);
            take.Frames.RemoveAt(100);
            if (oddConfidences)
                for (int i = 120; i < take.Frames.Count; i++)
                    take.Frames[i].Bodies[0].Confidences[(int)KinectV2Joint.ElbowLeft] = 0.25f;
            var copy = new BodyRecording(take.JointSet, take.NominalRate, take.SourceName);
            foreach (var frame in take.Frames)
                copy.Frames.Add(frame.Clone());
            var settings = new BakeSettings { Filter = filter, ZeroLag = zeroLag };
            var expected = ClipBaker.Solve(take, Mannequin.Create(), settings);
            var actual = ClipBaker.SolveConsuming(copy, Mannequin.Create(), settings);

            Assert.That(actual.FrameCount, Is.EqualTo(expected.FrameCount));
            var a = new HumanoidPose();
            for (int i = 0; i < expected.FrameCount; i++)
            {
                actual.GetPose(i, a);
                Assert.That(Differs(expected.Poses[i], a), Is.Null, $"frame {i}");
            }
        }

        /// <summary>The first field where the two poses differ (bitwise), or null.</summary>
        internal static string? Differs(HumanoidPose e, HumanoidPose a)
        {
            if (e.HipsPosition != a.HipsPosition || e.IsValid != a.IsValid)
                return $"hips {a.HipsPosition} valid {a.IsValid}, expected {e.HipsPosition} {e.IsValid}";
            for (int b = 0; b < HumanBones.Count; b++)
            {
                if (!Same(e.LocalRotations[b], a.LocalRotations[b]) || !Same(e.WorldRotations[b], a.WorldRotations[b]))
                    return $"bone {(HumanBone)b}: rotation {a.LocalRotations[b]} / {a.WorldRotations[b]}, expected {e.LocalRotations[b]} / {e.WorldRotations[b]}";
                if (e.WorldPositions[b] != a.WorldPositions[b] || e.Confidence[b] != a.Confidence[b])
                    return $"bone {(HumanBone)b}: position {a.WorldPositions[b]} confidence {a.Confidence[b]}, expected {e.WorldPositions[b]} {e.Confidence[b]}";
            }
            return null;
        }

        private static bool Same(Quaternion x, Quaternion y) => x.X == y.X && x.Y == y.Y && x.Z == y.Z && x.W == y.W;
    }
}
