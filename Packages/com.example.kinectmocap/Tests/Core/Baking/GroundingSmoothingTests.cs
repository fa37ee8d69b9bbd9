// The grounding's smoothing over time (GroundingHeightSmoother) keeps what the grounding is for: a hop
// still leaves the floor as high as the truth's, and an unfiltered bake is grounded frame by frame as before.
using System;
using NUnit.Framework;

namespace KinectMocap.Tests
{
    public sealed class GroundingSmoothingTests
    {
        private static SimulatedRecording Simulate(IMotion motion, int seed, float sigma)
        {
            var sensor = SensorSimulator.DefaultSensor(seed);
            sensor.Settings.NoiseModel = SensorNoiseModel.White;
            sensor.Settings.NoiseSigma = sigma;
            // Frame for frame with the truth: no drops, no timestamp jitter; the noise stays.
            sensor.Settings.DropRate = 0f;
            sensor.Settings.TimestampJitter = 0f;
            return new SensorSimulator(motion).Simulate(Math.Min(6.0, motion.Duration), sensor);
        }

        /// <summary>The highest the lower foot gets over the take (metres above the floor): the flight of a hop.</summary>
        private static float Flight(SolvedTake solved)
        {
            var rest = FootMeasure.RestHeights(solved.Avatar);
            float highest = float.MinValue;
            foreach (var pose in solved.Poses)
                highest = Math.Max(highest, FootMeasure.Height(b => pose.WorldPositions[(int)b], rest, solved.Avatar, -1));
            return highest;
        }

        private static float TruthFlight(SimulatedRecording run, IMotion motion)
        {
            var avatar = motion.Avatar;
            var rest = FootMeasure.RestHeights(avatar);
            float highest = float.MinValue;
            foreach (var truth in run.Truth)
                highest = Math.Max(highest, FootMeasure.Height(b => truth.AvatarPositions![avatar.GetJoint(b)], rest, avatar, -1, -1f));
            return highest;
        }

        [TestCase(1)]
        [TestCase(2)]
        public void Hop_StillLeavesTheFloor(int seed)
        {
            var motion = new ProceduralMotion(Mannequin.Create(), ProceduralClip.Hop);
            var run = Simulate(motion, seed, 0.01f);
            float truth = TruthFlight(run, motion);
            var none = ClipBaker.Solve(run.Recording, Mannequin.Create(), new BakeSettings { Filter = BodyFilterPreset.None });
            var filtered = ClipBaker.Solve(run.Recording, Mannequin.Create(), new BakeSettings { Filter = BodyFilterPreset.Default });
            TestContext.WriteLine($"seed {seed}: flight truth {truth * 1000:F1} mm, none {Flight(none) * 1000:F1} mm, default {Flight(filtered) * 1000:F1} mm");
            Assert.That(truth, Is.GreaterThan(0.05f), "the hop should leave the floor");
            Assert.That(Flight(filtered), Is.InRange(0.85f * truth, 1.15f * truth + 0.01f), "the default's flight against the truth's");
        }

        // Noise-free and unfiltered, the grounding is still per frame (no smoothing): each frame's lower foot is
        // where the truth's is.
        [Test]
        public void NoiseFreeUnfiltered_FollowsTheTruthFrameByFrame()
        {
            var motion = new ProceduralMotion(Mannequin.Create(), ProceduralClip.Hop);
            var run = Simulate(motion, 1, 0f);
            var solved = ClipBaker.Solve(run.Recording, Mannequin.Create(), new BakeSettings { Filter = BodyFilterPreset.None });
            Assert.That(solved.FrameCount, Is.EqualTo(run.Truth.Count));
            var rest = FootMeasure.RestHeights(solved.Avatar);
            var truthRest = FootMeasure.RestHeights(motion.Avatar);
            double worst = 0;
            for (int i = 0; i < run.Truth.Count; i++)
            {
                var pose = solved.Poses[i];
                var truth = run.Truth[i].AvatarPositions!;
                float h = FootMeasure.Height(b => pose.WorldPositions[(int)b], rest, solved.Avatar, -1);
                float t = FootMeasure.Height(b => truth[motion.Avatar.GetJoint(b)], truthRest, motion.Avatar, -1, -1f);
                worst = Math.Max(worst, Math.Abs(h - t));
            }
            TestContext.WriteLine($"worst lower-foot height difference {worst * 1000:F2} mm");
            Assert.That(worst, Is.LessThan(0.002));
        }
    }
}
