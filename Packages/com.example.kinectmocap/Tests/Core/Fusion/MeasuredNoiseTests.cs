// The measured-noise weights: two sensors equally noisy, one read between its frames, must measure equal; noise
// that grows from behind is measured per view.
using System;
using System.Numerics;
using NUnit.Framework;

namespace KinectMocap.Tests
{
    public sealed class MeasuredNoiseTests
    {
        private const long Frame = 333_333;
        private const float Sigma = 0.01f;

        private static readonly int[] s_same = Identity();

        private static int[] Identity()
        {
            var map = new int[25];
            for (int j = 0; j < 25; j++)
                map[j] = j;
            return map;
        }

        /// <summary>Every joint swings 20 cm at 0.5 Hz (sensor time = reference time), sampled every frame from
        /// <paramref name="phase"/> ticks, with white noise of <see cref="Sigma"/> per axis.</summary>
        private static BodyRecording Swinging(long phase, int frames, int seed) => Swinging(phase, frames, seed, _ => Sigma);

        /// <summary>As <see cref="Swinging(long, int, int)"/>, frame i with noise <paramref name="sigma"/>(i) per axis.</summary>
        private static BodyRecording Swinging(long phase, int frames, int seed, Func<int, float> sigma)
        {
            var random = new Random(seed);
            float Noise()
            {
                // Box-Muller: a standard normal deviate.
                double u = 1.0 - random.NextDouble(), v = random.NextDouble();
                return (float)(Math.Sqrt(-2.0 * Math.Log(u)) * Math.Cos(2.0 * Math.PI * v)) * Sigma;
            }
            var recording = new BodyRecording(JointSets.KinectV2, FrameRate.Kinect30, "swinging");
            for (int i = 0; i < frames; i++)
            {
                long t = phase + i * Frame;
                var body = recording.AddFrame(t).AddBody();
                body.TrackingId = 1;
                body.IsTracked = true;
                float x = 0.2f * MathF.Sin(MathF.PI * t / 1e7f);
                float n = sigma(i) / Sigma;
                for (int j = 0; j < 25; j++)
                    body.SetJoint(j, new Vector3(x + n * Noise(), j * 0.05f + n * Noise(), 2f + n * Noise()), JointTrackingState.Tracked);
            }
            return recording;
        }

        /// <summary>B's precision over A's after 10 s, B's frames half a frame after A's, both read at A's
        /// instants; <paramref name="recorded"/>: measured on each stream's recorded frame, else on the samples.</summary>
        private static double PrecisionRatio(bool recorded, int seed)
        {
            var streams = new[] { new AlignedStream(Swinging(0, 300, seed), ClockModel.Identity), new AlignedStream(Swinging(Frame / 2, 300, seed + 1), ClockModel.Identity) };
            var sample = new[] { new BodyFrame(), new BodyFrame() };
            var noise = new MeasuredNoise(2);
            for (int i = 2; i < 297; i++)
            {
                long t = i * Frame;
                for (int k = 0; k < 2; k++)
                {
                    Assert.That(streams[k].TrySample(t, sample[k]), Is.True);
                    var frame = recorded ? streams[k].Recorded! : sample[k];
                    noise.Observe(k, frame.Timestamp, frame.Bodies[0].Positions, frame.Bodies[0].States, s_same);
                }
                noise.EndFrame();
            }
            Assert.That(noise.IsWarm(0) && noise.IsWarm(1), Is.True);
            return noise.Precision(1) / noise.Precision(0);
        }

        [TestCase(3)]
        [TestCase(8)]
        public void EquallyNoisySensors_MeasureEqual_OnTheirRecordedFrames(int seed)
        {
            double ratio = PrecisionRatio(true, seed);
            TestContext.WriteLine($"seed {seed}: B/A precision {ratio:0.000} on recorded frames, {PrecisionRatio(false, seed):0.000} on the midpoint samples");
            Assert.That(ratio, Is.InRange(0.75, 1.33));
        }

        [Test]
        public void OnMidpointSamples_TheInterpolatedSensorLooksQuieter()
        {
            // Why the recorded frames are used: a midpoint's second difference has 1/6 of a frame's noise variance.
            Assert.That(PrecisionRatio(false, 3), Is.GreaterThan(4.0));
        }

        /// <summary>A seen from the front throughout; B from the front for 10 s, then from behind for 10 s with three
        /// times the noise: B's view bins measure 9x the variance behind, A's equal B's front, and a view neither has
        /// been seen from is not guessed.</summary>
        [TestCase(3)]
        [TestCase(8)]
        public void NoiseGrowingFromBehind_IsMeasuredPerView(int seed)
        {
            const int frames = 600;
            var a = Swinging(0, frames, seed);
            var b = Swinging(Frame / 2, frames, seed + 1, i => i < frames / 2 ? Sigma : 3f * Sigma);
            var noise = new MeasuredNoise(2);
            for (int i = 0; i < frames; i++)
            {
                var fa = a.Frames[i].Bodies[0];
                var fb = b.Frames[i].Bodies[0];
                noise.Observe(0, a.Frames[i].Timestamp, fa.Positions, fa.States, s_same, 1f, null);
                noise.Observe(1, b.Frames[i].Timestamp, fb.Positions, fb.States, s_same, i < frames / 2 ? 1f : -1f, null);
                noise.EndFrame();
            }
            Assert.That(noise.TryPrecision(0, 1f, out float front0), Is.True);
            Assert.That(noise.TryPrecision(1, 1f, out float front1), Is.True);
            Assert.That(noise.TryPrecision(1, -1f, out float back1), Is.True);
            TestContext.WriteLine($"seed {seed}: B front/A front precision {front1 / front0:0.000}, B front/B back {front1 / back1:0.000}");
            Assert.That(front1 / front0, Is.InRange(0.8, 1.25), "equal noise from the front measures equal");
            Assert.That(front1 / back1, Is.InRange(7.0, 11.5), "three times the noise from behind: nine times the variance");
            Assert.That(noise.TryPrecision(1, 0f, out _), Is.False, "side-on was never seen");
            Assert.That(noise.TryPrecision(0, -1f, out _), Is.False, "nor A from behind");
            Assert.That(noise.TryPrecision(1, -0.9f, out float nearBack), Is.True, "near a measured view, that view's figure");
            Assert.That(nearBack, Is.EqualTo(back1).Within(1e-6f));
        }

        [Test]
        public void AFrameSeenAgain_IsNotCountedTwice()
        {
            var recording = Swinging(0, 40, 1);
            var twice = new MeasuredNoise(2);
            var once = new MeasuredNoise(2);
            for (int i = 0; i < 40; i++)
            {
                var body = recording.Frames[i].Bodies[0];
                for (int repeat = 0; repeat < 2; repeat++)
                {
                    twice.Observe(0, recording.Frames[i].Timestamp, body.Positions, body.States, s_same);
                    twice.Observe(1, recording.Frames[i].Timestamp, body.Positions, body.States, s_same);
                    twice.EndFrame();
                }
                once.Observe(0, recording.Frames[i].Timestamp, body.Positions, body.States, s_same);
                once.Observe(1, recording.Frames[i].Timestamp, body.Positions, body.States, s_same);
                once.EndFrame();
            }
            Assert.That(twice.Precision(0), Is.EqualTo(once.Precision(0)));
        }
    }
}
