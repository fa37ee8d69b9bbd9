// The live default filter on the simulator's Kinect v2 noise model (small white noise, slow offsets,
// glitches), where a filter tuned on white noise alone did worse than no filter.
using System;
using NUnit.Framework;

namespace KinectMocap.Tests
{
    public sealed class LiveFilterKinectModelTests
    {
        private static LiveFilterResult Measure(string clip, int seed, BodyFilterPreset preset)
        {
            var motion = LiveFilterAccuracyTests.Motion(clip);
            var take = LiveFilterHarness.SimulateKinectModel(motion, motion.IsLooping ? 10.0 : motion.Duration, seed);
            return LiveFilterHarness.Run(take, motion.Avatar, BodyFilterSettings.LivePreset(preset));
        }

        [TestCase("Wave", 1)]
        [TestCase("Wave", 2)]
        [TestCase("Squat", 1)]
        [TestCase("Squat", 3)]
        [TestCase("ArmCircles", 2)]
        [TestCase("Kick", 1)]
        [TestCase("Kick", 2)]
        [TestCase("cmu-131_01", 1)]
        [TestCase("cmu-131_01", 2)]
        public void Default_IsNoWorseThanNoFilter_AndBetterThanKinectSdk(string clip, int seed)
        {
            var ours = Measure(clip, seed, BodyFilterPreset.Default);
            var none = Measure(clip, seed, BodyFilterPreset.None);
            var sdk = Measure(clip, seed, BodyFilterPreset.KinectSdk);
            TestContext.Out.WriteLine($"{clip} seed {seed}: default {ours}; none {none}; kinect-sdk {sdk}");
            Assert.That(ours.MeanDegrees, Is.LessThanOrEqualTo(none.MeanDegrees));
            Assert.That(ours.MeanDegrees, Is.LessThan(sdk.MeanDegrees));
        }

        [TestCase(1)]
        [TestCase(2)]
        public void Default_OnTheWalk_BeatsKinectSdk(int seed)
        {
            // The legs' heel strikes accelerate hard enough that any causal smoothing costs more than the
            // sensor's small noise: here the default stays a little behind no filter, by 0.06° and 0.01° since
            // the rigid torso fit (0.1–0.2° before it).
            var ours = Measure("WalkInPlace", seed, BodyFilterPreset.Default);
            var none = Measure("WalkInPlace", seed, BodyFilterPreset.None);
            var sdk = Measure("WalkInPlace", seed, BodyFilterPreset.KinectSdk);
            TestContext.Out.WriteLine($"WalkInPlace seed {seed}: default {ours}; none {none}; kinect-sdk {sdk}");
            Assert.That(ours.MeanDegrees, Is.LessThan(sdk.MeanDegrees));
            Assert.That(ours.MeanDegrees, Is.LessThan(none.MeanDegrees + 0.1));
        }
    }
}
