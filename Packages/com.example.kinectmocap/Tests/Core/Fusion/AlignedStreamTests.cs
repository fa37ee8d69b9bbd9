// Aligned streams: a sensor's frames read at reference instants through its clock, interpolated between
// neighbours, silent across long gaps and outside the recording.
using System.Numerics;
using NUnit.Framework;

namespace KinectMocap.Tests
{
    public sealed class AlignedStreamTests
    {
        private const long Frame = 333_333;

        /// <summary>A body whose every joint sits at x = 1 m/s · t (sensor clock), frames every 1/30 s
        /// from sensor time <paramref name="start"/>, except the indices in <paramref name="missing"/>.</summary>
        private static BodyRecording Moving(long start, int frames, params int[] missing)
        {
            var recording = new BodyRecording(JointSets.KinectV2, FrameRate.Kinect30, "moving");
            for (int i = 0; i < frames; i++)
            {
                if (System.Array.IndexOf(missing, i) >= 0)
                    continue;
                var frame = recording.AddFrame(start + i * Frame);
                var body = frame.AddBody();
                body.TrackingId = 5;
                body.IsTracked = true;
                for (int j = 0; j < 25; j++)
                    body.SetJoint(j, new Vector3(i * Frame / 1e7f, j * 0.01f, 2f), JointTrackingState.Tracked);
            }
            return recording;
        }

        [Test]
        public void HalfAFrameApart_InterpolatesTheJoints_ThroughTheClockOffset()
        {
            // The sensor clock reads 7 s ahead of the reference; sample halfway between its frames 3 and 4.
            var stream = new AlignedStream(Moving(70_000_000, 30), ClockModel.FromOffset(70_000_000));
            var output = new BodyFrame();
            long reference = 3 * Frame + Frame / 2;
            Assert.That(stream.TrySample(reference, output), Is.True);
            Assert.That(output.Timestamp, Is.EqualTo(reference), "stamped with the reference instant");
            Assert.That(output.BodyCount, Is.EqualTo(1));
            Assert.That(output.Bodies[0].Positions[3].X, Is.EqualTo(3.5f * Frame / 1e7f).Within(1e-5f));
            Assert.That(output.Bodies[0].Positions[3].Y, Is.EqualTo(0.03f).Within(1e-6f));
        }

        [Test]
        public void Recorded_IsTheFrameNearestTheInstant_Unchanged_OrNullWhenSilent()
        {
            var recording = Moving(70_000_000, 30);
            var stream = new AlignedStream(recording, ClockModel.FromOffset(70_000_000));
            var output = new BodyFrame();
            Assert.That(stream.TrySample(3 * Frame + Frame / 3, output), Is.True);
            Assert.That(stream.Recorded, Is.SameAs(recording.Frames[3]), "a third of the way to frame 4");
            Assert.That(stream.TrySample(3 * Frame + 2 * Frame / 3, output), Is.True);
            Assert.That(stream.Recorded, Is.SameAs(recording.Frames[4]));
            Assert.That(stream.Recorded!.Timestamp, Is.EqualTo(70_000_000 + 4 * Frame), "on the sensor's clock");
            Assert.That(stream.TrySample(40 * Frame, output), Is.False);
            Assert.That(stream.Recorded, Is.Null);
        }

        [Test]
        public void BlendVariance_IsTheBlendsShareOfAFramesNoise_1ForAFrameReadAsRecorded()
        {
            var stream = new AlignedStream(Moving(0, 30), ClockModel.Identity);
            var output = new BodyFrame();
            Assert.That(stream.TrySample(3 * Frame + Frame / 2, output), Is.True);
            Assert.That(stream.BlendVariance, Is.EqualTo(0.5f).Within(1e-4f), "the midpoint: (1/2)² + (1/2)²");
            Assert.That(stream.TrySample(3 * Frame + Frame / 4, output), Is.True);
            Assert.That(stream.BlendVariance, Is.EqualTo(0.625f).Within(1e-3f), "a quarter: (3/4)² + (1/4)²");
            Assert.That(stream.TrySample(3 * Frame, output), Is.True);
            Assert.That(stream.BlendVariance, Is.EqualTo(1f), "frame 3 as recorded");
            Assert.That(stream.TrySample(3 * Frame + Frame / 2, output), Is.True);
            Assert.That(stream.TrySample(40 * Frame, output), Is.False);
            Assert.That(stream.BlendVariance, Is.EqualTo(1f), "nothing read: no blend");
        }

        [Test]
        public void ADroppedFrame_IsBridged_ALongGapAndTheOutsideAreSilent()
        {
            var stream = new AlignedStream(Moving(0, 60, 10, 20, 21, 22, 23, 24, 25, 26), ClockModel.Identity);
            var output = new BodyFrame();
            Assert.That(stream.TrySample(10 * Frame, output), Is.True, "one missing frame");
            Assert.That(output.Bodies[0].Positions[0].X, Is.EqualTo(10 * Frame / 1e7f).Within(1e-5f));
            Assert.That(stream.TrySample(23 * Frame, output), Is.False, "seven missing frames: 0.27 s with nothing seen");
            Assert.That(stream.TrySample(19 * Frame + Frame / 4, output), Is.True, "a quarter frame after the last frame before the gap");
            Assert.That(stream.TrySample(-Frame, output), Is.False, "before the recording");
            Assert.That(stream.TrySample(59 * Frame + Frame / 3, output), Is.True, "within half a frame of the end");
            Assert.That(stream.TrySample(61 * Frame, output), Is.False, "after it");
            // Backwards after forwards: the cursor falls back to bisection.
            Assert.That(stream.TrySample(5 * Frame, output), Is.True);
            Assert.That(output.Bodies[0].Positions[0].X, Is.EqualTo(5 * Frame / 1e7f).Within(1e-5f));
        }

        [Test]
        public void Drift_StretchesTheSensorsTimeline()
        {
            // A 1000 ppm fast clock: at reference 10 s the sensor reads 10.01 s, i.e. its frame 300.3.
            var stream = new AlignedStream(Moving(0, 400), new ClockModel(0, 1.001));
            var output = new BodyFrame();
            Assert.That(stream.TrySample(100_000_000, output), Is.True);
            Assert.That(output.Bodies[0].Positions[0].X, Is.EqualTo(10.01f).Within(1e-4f));
        }

        [Test]
        public void AnInstantOnAFrame_ReadsThatFrame_NotTheWeakerStateOfItsNeighbour()
        {
            var recording = Moving(0, 10);
            // Frame 4's hand is only inferred; frame 3 is tracked throughout.
            recording.Frames[4].Bodies[0].States[7] = JointTrackingState.Inferred;
            var stream = new AlignedStream(recording, ClockModel.Identity);
            var output = new BodyFrame();
            foreach (long off in new long[] { 0, 2, -2, AlignedStream.DefaultSnapTicks })
            {
                Assert.That(stream.TrySample(3 * Frame + off, output), Is.True);
                Assert.That(output.Bodies[0].States[7], Is.EqualTo(JointTrackingState.Tracked), $"frame 3 {off:+0;-0;0} ticks");
                Assert.That(output.Bodies[0].Positions[7].X, Is.EqualTo(3 * Frame / 1e7f).Within(1e-6f));
                Assert.That(output.Timestamp, Is.EqualTo(3 * Frame + off));
            }
            // Between frames the blend takes the weaker state, and a frame a snap before frame 4 reads frame 4.
            Assert.That(stream.TrySample(3 * Frame + Frame / 3, output), Is.True);
            Assert.That(output.Bodies[0].States[7], Is.EqualTo(JointTrackingState.Inferred));
            Assert.That(output.Bodies[0].Positions[7].X, Is.EqualTo((3 * Frame + Frame / 3) / 1e7f).Within(1e-5f));
            Assert.That(stream.TrySample(4 * Frame - 10, output), Is.True);
            Assert.That(output.Bodies[0].States[7], Is.EqualTo(JointTrackingState.Inferred));
            Assert.That(output.Bodies[0].Positions[7].X, Is.EqualTo(4 * Frame / 1e7f).Within(1e-6f));
            Assert.Throws<System.ArgumentOutOfRangeException>(() => stream.SnapTicks = -1);
            Assert.Throws<System.ArgumentOutOfRangeException>(() => stream.SnapTicks = Frame / 2 + 1);
            // The same instant read with the next frame not yet recorded (as the hub reads a reference frame that
            // just arrived) and with it (offline) gives the same frame.
            var partial = Moving(0, 4);
            var early = new BodyFrame();
            Assert.That(new AlignedStream(partial, ClockModel.Identity).TrySample(3 * Frame, early), Is.True);
            Assert.That(stream.TrySample(3 * Frame, output), Is.True);
            for (int j = 0; j < 25; j++)
            {
                Assert.That(output.Bodies[0].States[j], Is.EqualTo(early.Bodies[0].States[j]));
                Assert.That(output.Bodies[0].Positions[j], Is.EqualTo(early.Bodies[0].Positions[j]));
            }
        }
    }
}
