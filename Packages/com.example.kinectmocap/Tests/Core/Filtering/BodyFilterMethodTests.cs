// BodyFilter's Holt and alpha-beta paths: each joint is its own filter, tracking states, gaps, no allocation.
using System;
using System.Numerics;
using NUnit.Framework;

namespace KinectMocap.Tests
{
    public sealed class BodyFilterMethodTests
    {
        private const float Dt = 1f / 30f;
        private static readonly JointSet Set = JointSets.KinectV2;

        [Test]
        public void KinectSdkPreset_IsTheHoltFilterPerJoint_WithDoubledRadiiForInferred_AndHoldsNotTracked()
        {
            var settings = BodyFilterSettings.LivePreset(BodyFilterPreset.KinectSdk);
            Assert.That(settings.Method, Is.EqualTo(BodyFilterMethod.Holt));
            var filter = new BodyFilter(Set, settings);
            var reference = new HoltJointFilter[Set.Count];
            var pose = TestPoses.KinectV2TPose();
            var body = TestPoses.TrackedBody(pose);
            var noise = new GaussianNoise(12);
            var input = new Vector3[Set.Count];
            var states = new JointTrackingState[Set.Count];
            for (int i = 0; i < 200; i++)
            {
                for (int j = 0; j < Set.Count; j++)
                {
                    states[j] = (i + 2 * j) % 17 == 0 ? JointTrackingState.NotTracked : (i + j) % 4 == 0 ? JointTrackingState.Inferred : JointTrackingState.Tracked;
                    input[j] = pose[j] + new Vector3(0.002f * i, 0f, 0f) + noise.NextVector(0.02);
                    body.SetJoint(j, input[j], states[j]);
                }
                filter.Step(body, Dt);
                for (int j = 0; j < Set.Count; j++)
                {
                    if (states[j] == JointTrackingState.NotTracked)
                    {
                        if (reference[j].IsInitialized)
                            Assert.That(body.Positions[j], Is.EqualTo(reference[j].Value), $"frame {i} joint {j} holds");
                        Assert.That(body.States[j], Is.EqualTo(JointTrackingState.NotTracked));
                        continue;
                    }
                    var p = states[j] == JointTrackingState.Inferred ? HoltParameters.KinectSdkSample.ForInferred() : HoltParameters.KinectSdkSample;
                    Assert.That(body.Positions[j], Is.EqualTo(reference[j].Step(input[j], p)), $"frame {i} joint {j}");
                }
            }
        }

        [Test]
        public void AlphaBetaPath_IsTheAlphaBetaFilterPerJoint_OverTheTimeSinceItsLastSample()
        {
            var settings = BodyFilterSettings.LivePreset(BodyFilterPreset.Default);
            Assert.That(settings.Method, Is.EqualTo(BodyFilterMethod.AlphaBeta));
            // The per-joint filter alone; the torso fit after it has tests of its own (TorsoRigidFitTests).
            settings.RigidTorso = false;
            var filter = new BodyFilter(Set, settings);
            var reference = new AlphaBetaJointFilter[Set.Count];
            var elapsed = new float[Set.Count];
            var pose = TestPoses.KinectV2TPose();
            var body = TestPoses.TrackedBody(pose);
            var noise = new GaussianNoise(13);
            var input = new Vector3[Set.Count];
            var inferred = settings.AlphaBeta.Scaled(settings.InferredCutoffScale);
            for (int i = 0; i < 300; i++)
            {
                for (int j = 0; j < Set.Count; j++)
                {
                    // Joint 5 drops out for 9 frames (0.3 s, past the restart gap), others for one now and then.
                    bool lost = (j == 5 && i >= 100 && i < 109) || (i + 3 * j) % 23 == 0;
                    var state = lost ? JointTrackingState.NotTracked : (i + j) % 6 == 0 ? JointTrackingState.Inferred : JointTrackingState.Tracked;
                    input[j] = pose[j] + new Vector3(0f, 0.3f * MathF.Sin(i * 0.1f), 0f) + noise.NextVector(0.01);
                    body.SetJoint(j, input[j], state);
                }
                filter.Step(body, Dt);
                for (int j = 0; j < Set.Count; j++)
                {
                    elapsed[j] += Dt;
                    var state = body.States[j];
                    if (state == JointTrackingState.NotTracked)
                    {
                        var held = reference[j].IsInitialized ? reference[j].Value : input[j];
                        Assert.That(body.Positions[j], Is.EqualTo(held), $"frame {i} joint {j} holds");
                        continue;
                    }
                    float step = i == 0 ? 0f : elapsed[j];
                    if (step > 0.2f)
                        reference[j].Reset();
                    var expected = reference[j].Step(input[j], step, state == JointTrackingState.Tracked ? settings.AlphaBeta : inferred);
                    elapsed[j] = 0f;
                    Assert.That(body.Positions[j], Is.EqualTo(expected), $"frame {i} joint {j}");
                }
            }
        }

        [Test]
        public void SwitchingMethod_RestartsThePositions()
        {
            var settings = BodyFilterSettings.LivePreset(BodyFilterPreset.Default);
            var filter = new BodyFilter(Set, settings);
            var pose = TestPoses.KinectV2TPose();
            var body = TestPoses.TrackedBody(pose);
            for (int i = 0; i < 30; i++)
            {
                body.CopyFrom(TestPoses.TrackedBody(pose));
                filter.Step(body, Dt);
            }
            filter.Configure(BodyFilterSettings.LivePreset(BodyFilterPreset.KinectSdk));
            var moved = new Vector3[pose.Length];
            for (int j = 0; j < pose.Length; j++)
                moved[j] = pose[j] + new Vector3(0.5f, 0f, 0f);
            body.CopyFrom(TestPoses.TrackedBody(moved));
            filter.Step(body, Dt);
            for (int j = 0; j < pose.Length; j++)
                Assert.That(body.Positions[j], Is.EqualTo(moved[j]), "a fresh Holt filter passes its first sample");
        }

        [TestCase(BodyFilterPreset.Default)]
        [TestCase(BodyFilterPreset.KinectSdk)]
        public void Step_AllocatesNothingAfterWarmUp(BodyFilterPreset preset)
        {
            var filter = new BodyFilter(Set, BodyFilterSettings.LivePreset(preset));
            var pose = TestPoses.KinectV2TPose();
            var body = TestPoses.TrackedBody(pose);
            body.HasOrientations = true;
            var noise = new Vector3[1010 * pose.Length];
            var gaussian = new GaussianNoise(2);
            for (int i = 0; i < noise.Length; i++)
                noise[i] = gaussian.NextVector(0.01);
            var turned = Quaternion.CreateFromAxisAngle(Vector3.UnitX, 0.1f);
            int next = 0;
            void Frame()
            {
                int i = next++;
                for (int j = 0; j < pose.Length; j++)
                {
                    var state = (i + j) % 13 == 0 ? JointTrackingState.NotTracked : (i + j) % 5 == 0 ? JointTrackingState.Inferred : JointTrackingState.Tracked;
                    body.SetJoint(j, pose[j] + noise[i * pose.Length + j], state);
                    body.Orientations[j] = i % 2 == 0 ? Quaternion.Identity : turned;
                }
                filter.Step(body, Dt);
            }
            for (int i = 0; i < 10; i++)
                Frame();
            Assert.That(AllocationMeter.Measure(Frame, 999), Is.EqualTo(0L));
        }
    }
}
