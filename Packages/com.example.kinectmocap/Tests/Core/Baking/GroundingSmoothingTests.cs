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

        [Test]
        public void Envelope_CoversEveryLift_AndRampsInAndOut()
        {
            var seconds = new double[31];
            for (int i = 0; i < seconds.Length; i++)
                seconds[i] = i / 30.0;
            var lift = new float[31];
            lift[15] = 0.004f;
            lift[16] = 0.006f;
            var original = (float[])lift.Clone();
            GroundingHeightSmoother.Envelope(lift, seconds);
            for (int i = 0; i < lift.Length; i++)
                Assert.That(lift[i], Is.GreaterThanOrEqualTo(original[i]), $"frame {i}");
            // 0.2 s either side at 30 fps: frames 10-21 lifted, no step over half the peak between neighbours.
            Assert.That(lift[9], Is.EqualTo(0f));
            Assert.That(lift[22], Is.EqualTo(0f));
            Assert.That(lift[12], Is.GreaterThan(0f).And.LessThan(0.006f));
            for (int i = 1; i < lift.Length; i++)
                Assert.That(Math.Abs(lift[i] - lift[i - 1]), Is.LessThan(0.002f), $"step at frame {i}");
        }

        [Test]
        public void Smooth_RemovesNoise_AndDoesNotSmoothAcrossAGap()
        {
            var rng = new Random(3);
            int n = 120;
            var seconds = new double[n];
            var offsets = new float[n];
            for (int i = 0; i < n; i++)
            {
                // Two runs 2 s apart (over the 1 s gap), 5 cm apart in height, each with 5 mm of noise.
                seconds[i] = i / 30.0 + (i >= 60 ? 2.0 : 0.0);
                offsets[i] = (i >= 60 ? 0.05f : 0f) + (float)(0.005 * (rng.NextDouble() * 2 - 1));
            }
            double before = Rms(offsets, 0, 60, 0f) + Rms(offsets, 60, 120, 0.05f);
            GroundingHeightSmoother.Smooth(offsets, seconds);
            double after = Rms(offsets, 0, 60, 0f) + Rms(offsets, 60, 120, 0.05f);
            TestContext.WriteLine($"noise RMS {before * 500:F2} mm -> {after * 500:F2} mm");
            Assert.That(after, Is.LessThan(0.5 * before), "noise left");
            Assert.That(Math.Abs(offsets[59]), Is.LessThan(0.005), "the first run's end is not pulled to the second");
            Assert.That(Math.Abs(offsets[60] - 0.05), Is.LessThan(0.005), "the second run's start is not pulled to the first");
        }

        private static double Rms(float[] values, int from, int to, float around)
        {
            double sum = 0;
            for (int i = from; i < to; i++)
                sum += (values[i] - around) * (values[i] - around);
            return Math.Sqrt(sum / (to - from));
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
