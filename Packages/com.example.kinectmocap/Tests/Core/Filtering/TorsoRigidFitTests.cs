// TorsoRigidFit: the pelvis and chest joints put on a rigid shape fitted to them, and how the live presets use it.
using System;
using System.Numerics;
using NUnit.Framework;

namespace KinectMocap.Tests
{
    public sealed class TorsoRigidFitTests
    {
        private const float Dt = 1f / 30f;

        private static readonly int[] Torso =
        {
            (int)KinectV2Joint.SpineBase, (int)KinectV2Joint.HipLeft, (int)KinectV2Joint.HipRight, (int)KinectV2Joint.SpineMid,
            (int)KinectV2Joint.SpineShoulder, (int)KinectV2Joint.ShoulderLeft, (int)KinectV2Joint.ShoulderRight, (int)KinectV2Joint.Neck,
        };

        /// <summary>The T-pose turned by <paramref name="frame"/> × 1° about +Y and walked 2 cm per frame along +Z, 2.5 m away.</summary>
        private static Vector3[] Moved(Vector3[] pose, int frame)
        {
            var turn = Quaternion.CreateFromAxisAngle(Vector3.UnitY, frame * MathF.PI / 180f);
            var moved = new Vector3[pose.Length];
            for (int j = 0; j < pose.Length; j++)
                moved[j] = Vector3.Transform(pose[j], turn) + new Vector3(0f, 0f, 2.5f + 0.02f * frame);
            return moved;
        }

        private static bool IsTorso(int joint) => Array.IndexOf(Torso, joint) >= 0;

        [Test]
        public void ARigidlyMovingTorso_WithoutNoise_IsLeftWhereItIs()
        {
            var pose = TestPoses.KinectV2TPose();
            var fit = new TorsoRigidFit();
            var body = TestPoses.TrackedBody(pose);
            for (int i = 0; i < 90; i++)
            {
                var truth = Moved(pose, i);
                body.CopyFrom(TestPoses.TrackedBody(truth));
                fit.Step(body, Dt);
                for (int j = 0; j < pose.Length; j++)
                    Assert.That(Vector3.Distance(body.Positions[j], truth[j]), Is.LessThan(1e-4f), $"frame {i} joint {(KinectV2Joint)j}");
            }
        }

        [Test]
        public void WhiteNoiseOnTheHipsAndShoulders_DropsByAQuarterOrMore_AndNoOtherJointMoves()
        {
            var pose = TestPoses.KinectV2TPose();
            var fit = new TorsoRigidFit();
            var noise = new GaussianNoise(21);
            var body = TestPoses.TrackedBody(pose);
            double inputSquares = 0, outputSquares = 0;
            int count = 0;
            for (int i = 0; i < 300; i++)
            {
                var truth = Moved(pose, i);
                var measured = new Vector3[pose.Length];
                for (int j = 0; j < pose.Length; j++)
                    measured[j] = truth[j] + noise.NextVector(0.015);
                body.CopyFrom(TestPoses.TrackedBody(measured));
                fit.Step(body, Dt);
                for (int j = 0; j < pose.Length; j++)
                {
                    if (!IsTorso(j))
                    {
                        Assert.That(body.Positions[j], Is.EqualTo(measured[j]), $"frame {i}: {(KinectV2Joint)j} is not a torso joint");
                        continue;
                    }
                    if (i < 30)
                        continue;
                    inputSquares += (measured[j] - truth[j]).LengthSquared();
                    outputSquares += (body.Positions[j] - truth[j]).LengthSquared();
                    count++;
                }
            }
            double ratio = Math.Sqrt(outputSquares / inputSquares);
            TestContext.Out.WriteLine($"torso joints' RMS error after the fit: {ratio:F2} of the input's ({Math.Sqrt(inputSquares / count) * 1000:F1} mm)");
            // Keeping 6 of 12 (pelvis) and 6 of 15 (chest) coordinates: about 0.7 and 0.63 of the noise; the shape's own noise adds a little.
            Assert.That(ratio, Is.LessThan(0.75));
        }

        [Test]
        public void ANotTrackedJoint_IsNotMoved_AndAGroupWithTwoJointsLeftIsNotFitted()
        {
            var pose = TestPoses.KinectV2TPose();
            var fit = new TorsoRigidFit();
            var noise = new GaussianNoise(22);
            var body = TestPoses.TrackedBody(pose);
            for (int i = 0; i < 40; i++)
            {
                var measured = Moved(pose, i);
                for (int j = 0; j < pose.Length; j++)
                    measured[j] += noise.NextVector(0.01);
                body.CopyFrom(TestPoses.TrackedBody(measured));
                if (i >= 20)
                {
                    // The chest loses its left shoulder; the pelvis keeps only SpineBase and HipLeft.
                    body.SetJoint((int)KinectV2Joint.ShoulderLeft, new Vector3(9f, 9f, 9f), JointTrackingState.NotTracked);
                    body.SetJoint((int)KinectV2Joint.HipRight, measured[(int)KinectV2Joint.HipRight], JointTrackingState.NotTracked);
                    body.SetJoint((int)KinectV2Joint.SpineMid, new Vector3(float.NaN, 0f, 0f), JointTrackingState.Tracked);
                }
                fit.Step(body, Dt);
                if (i < 20)
                    continue;
                Assert.That(body.Positions[(int)KinectV2Joint.ShoulderLeft], Is.EqualTo(new Vector3(9f, 9f, 9f)), $"frame {i}");
                Assert.That(body.Positions[(int)KinectV2Joint.HipRight], Is.EqualTo(measured[(int)KinectV2Joint.HipRight]), $"frame {i}");
                Assert.That(body.Positions[(int)KinectV2Joint.SpineBase], Is.EqualTo(measured[(int)KinectV2Joint.SpineBase]), $"frame {i}: pelvis not fitted");
                Assert.That(body.Positions[(int)KinectV2Joint.HipLeft], Is.EqualTo(measured[(int)KinectV2Joint.HipLeft]), $"frame {i}: pelvis not fitted");
                // The chest still has SpineShoulder, ShoulderRight and Neck: fitted, so moved a little.
                Assert.That(body.Positions[(int)KinectV2Joint.ShoulderRight], Is.Not.EqualTo(measured[(int)KinectV2Joint.ShoulderRight]), $"frame {i}: chest fitted");
                Assert.That(Vector3.Distance(body.Positions[(int)KinectV2Joint.ShoulderRight], measured[(int)KinectV2Joint.ShoulderRight]), Is.LessThan(0.05f), $"frame {i}");
            }
        }

        [Test]
        public void ADtThatIsNotPositive_FitsWithTheShapeAsItIs_AndDoesNotUpdateIt()
        {
            var pose = TestPoses.KinectV2TPose();
            var fit = new TorsoRigidFit();
            var body = TestPoses.TrackedBody(pose);
            for (int i = 0; i < 10; i++)
            {
                body.CopyFrom(TestPoses.TrackedBody(Moved(pose, i)));
                fit.Step(body, Dt);
            }
            // The left hip 5 cm off the shape: the fit spreads it over the pelvis, and only a valid dt lets
            // the shape learn it.
            var shifted = Moved(pose, 10);
            shifted[(int)KinectV2Joint.HipLeft] += new Vector3(0.05f, 0f, 0f);
            Vector3 first = default;
            foreach (float dt in new[] { 0f, -Dt, float.NaN, float.PositiveInfinity, 0f })
            {
                body.CopyFrom(TestPoses.TrackedBody(shifted));
                fit.Step(body, dt);
                var hip = body.Positions[(int)KinectV2Joint.HipLeft];
                if (first == default)
                    first = hip;
                Assert.That(hip, Is.EqualTo(first), $"dt {dt}: the same fit every time");
                Assert.That(Vector3.Distance(hip, shifted[(int)KinectV2Joint.HipLeft]), Is.GreaterThan(0.02f), $"dt {dt}: most of the offset is fitted away");
            }
            for (int i = 0; i < 60; i++)
            {
                body.CopyFrom(TestPoses.TrackedBody(shifted));
                fit.Step(body, Dt);
            }
            Assert.That(Vector3.Distance(body.Positions[(int)KinectV2Joint.HipLeft], shifted[(int)KinectV2Joint.HipLeft]), Is.LessThan(0.002f),
                "after 2 s the shape has taken the offset up");
        }

        [Test]
        public void CoincidentOrHugeJoints_AreLeftAsTheyAre_AndTheShapeRestarts()
        {
            var fit = new TorsoRigidFit();
            var everywhere = new Vector3[25];
            var body = TestPoses.TrackedBody(everywhere);
            fit.Step(body, Dt);
            fit.Step(body, Dt);
            for (int j = 0; j < everywhere.Length; j++)
                Assert.That(body.Positions[j], Is.EqualTo(Vector3.Zero), $"all joints at one point: no rotation to fit ({(KinectV2Joint)j})");
            var pose = TestPoses.KinectV2TPose();
            for (int i = 0; i < 5; i++)
            {
                body.CopyFrom(TestPoses.TrackedBody(Moved(pose, i)));
                fit.Step(body, Dt);
            }
            for (int j = 0; j < pose.Length; j++)
                Assert.That(Vector3.Distance(body.Positions[j], Moved(pose, 4)[j]), Is.LessThan(1e-4f), $"restarted shape, {(KinectV2Joint)j}");
            var huge = new Vector3[25];
            for (int j = 0; j < pose.Length; j++)
                huge[j] = pose[j] * 3e37f;
            body.CopyFrom(TestPoses.TrackedBody(huge));
            fit.Step(body, Dt);
            for (int j = 0; j < pose.Length; j++)
                Assert.That(Rotations.IsFinite(body.Positions[j]), Is.True, $"{(KinectV2Joint)j} stays finite");
        }

        [Test]
        public void Step_AllocatesNothingAfterWarmUp()
        {
            var pose = TestPoses.KinectV2TPose();
            var fit = new TorsoRigidFit();
            var body = TestPoses.TrackedBody(pose);
            var noise = new Vector3[1010 * pose.Length];
            var gaussian = new GaussianNoise(23);
            for (int i = 0; i < noise.Length; i++)
                noise[i] = gaussian.NextVector(0.01);
            int next = 0;
            void Frame()
            {
                int i = next++;
                for (int j = 0; j < pose.Length; j++)
                {
                    var state = (i + j) % 11 == 0 ? JointTrackingState.NotTracked : (i + j) % 5 == 0 ? JointTrackingState.Inferred : JointTrackingState.Tracked;
                    body.SetJoint(j, pose[j] + noise[i * pose.Length + j], state);
                }
                fit.Step(body, Dt);
            }
            for (int i = 0; i < 10; i++)
                Frame();
            Assert.That(AllocationMeter.Measure(Frame, 999), Is.EqualTo(0L));
        }

        [TestCase(BodyFilterPreset.Default, true)]
        [TestCase(BodyFilterPreset.Smooth, true)]
        [TestCase(BodyFilterPreset.Responsive, true)]
        [TestCase(BodyFilterPreset.KinectSdk, false)]
        [TestCase(BodyFilterPreset.None, false)]
        public void TheLivePresetsThatRunAlphaBeta_FitTheTorso_AndOfflineSettingsDoNot(BodyFilterPreset preset, bool expected)
        {
            Assert.That(BodyFilterSettings.LivePreset(preset).RigidTorso, Is.EqualTo(expected));
            Assert.That(BodyFilterSettings.FromPreset(preset).RigidTorso, Is.False);
            var copy = new BodyFilterSettings();
            copy.CopyFrom(BodyFilterSettings.LivePreset(preset));
            Assert.That(copy.RigidTorso, Is.EqualTo(expected));
        }

        [Test]
        public void BodyFilter_WithTheFit_DiffersFromWithout_OnlyAtTheTorso()
        {
            var pose = TestPoses.KinectV2TPose();
            var on = BodyFilterSettings.LivePreset(BodyFilterPreset.Default);
            var off = BodyFilterSettings.LivePreset(BodyFilterPreset.Default);
            off.RigidTorso = false;
            var withFit = new BodyFilter(JointSets.KinectV2, on);
            var without = new BodyFilter(JointSets.KinectV2, off);
            var noise = new GaussianNoise(24);
            bool moved = false;
            for (int i = 0; i < 60; i++)
            {
                var measured = Moved(pose, i);
                for (int j = 0; j < pose.Length; j++)
                    measured[j] += noise.NextVector(0.015);
                var a = TestPoses.TrackedBody(measured);
                var b = TestPoses.TrackedBody(measured);
                withFit.Step(a, Dt);
                without.Step(b, Dt);
                for (int j = 0; j < pose.Length; j++)
                {
                    if (!IsTorso(j))
                        Assert.That(a.Positions[j], Is.EqualTo(b.Positions[j]), $"frame {i} {(KinectV2Joint)j}");
                    else if (a.Positions[j] != b.Positions[j])
                        moved = true;
                }
            }
            Assert.That(moved, Is.True, "the fit moved the torso joints");
        }
    }
}
