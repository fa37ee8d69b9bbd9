// The hub's fusion path with the default measured-noise weights (each sensor's kept frame and blend variance
// handed to fusion) allocates nothing per frame once its timelines recycle their frames.
using System;
using System.Collections.Generic;
using System.Numerics;
using KinectMocap.Hub;
using NUnit.Framework;

namespace KinectMocap.Network.Tests
{
    public sealed class CoreFuserAllocationTests
    {
        private static readonly RigidPose BackPose = new RigidPose(new Vector3(0f, 0f, 5f), Quaternion.CreateFromAxisAngle(Vector3.UnitY, MathF.PI));

        [Test]
        public void TwoSensors_MeasuredWeights_AddAndTake_AllocateNothingPerFrame()
        {
            var front = new SimulatedSensor(0, RigidPose.Identity, 3);
            // Half a frame late, so every back sample is a blend and its kept frame is what the noise is measured on.
            var back = new SimulatedSensor(1, BackPose, 4) { PhaseTicks = 166_667 };
            foreach (var s in new[] { front, back })
            {
                s.Settings.DropRate = 0f;
                s.Settings.TimestampJitter = 0f;
            }
            var runs = new SensorSimulator(new ProceduralMotion(Mannequin.Create(), ProceduralClip.Turn)) { RecordAvatarTransforms = false }
                .Simulate(12, new[] { front, back });
            var frames = new[] { runs[0].Recording.Frames, runs[1].Recording.Frames };
            var rig = new RigCalibration(0);
            rig.Sensors.Add(SensorCalibration.Reference(0, DateTime.UtcNow));
            rig.Sensors.Add(new SensorCalibration(1, BackPose, 0.01, 0.01, CalibrationQuality.Good, DateTime.UtcNow, 300));
            // 60 frames kept per sensor: from the 61st on each timeline recycles its oldest frame.
            var fuser = new CoreFuser("front", rig, FusionPolicy.Weighted, new Dictionary<string, ClockModel> { ["back"] = ClockModel.Identity }, 1_000_000, 60);
            var options = new HubOptions();
            var sensors = new[]
            {
                new HubSensor(0, SensorUplink.Hello("front", JointSets.KinectV2, FrameRate.Kinect30, "take"), options, 0, Array.Empty<byte>()),
                new HubSensor(1, SensorUplink.Hello("back", JointSets.KinectV2, FrameRate.Kinect30, "take"), options, 0, Array.Empty<byte>()),
            };
            var output = new FusedOutput();
            int n = Math.Min(frames[0].Count, frames[1].Count);
            // 200 frames (6.7 s): the timelines recycle, the fused frame has grown, every view of the turn is measured.
            int fused = Feed(fuser, sensors, frames, output, 0, 200);
            Assert.That(fused, Is.GreaterThan(190));
            long allocated = Allocated(fuser, sensors, frames, output, 200, n, out int both);
            Assert.That(both, Is.GreaterThan((n - 200) * 9 / 10), "both sensors fused, not one passed through");
            Assert.That(allocated, Is.EqualTo(0), $"bytes allocated over {n - 200} frames");
        }

        /// <summary>The bytes this thread allocates feeding frames [from, to); in a method of its own so the
        /// assertion's operands are not counted.</summary>
        private static long Allocated(CoreFuser fuser, HubSensor[] sensors, List<BodyFrame>[] frames, FusedOutput output, int from, int to, out int both)
        {
            long before = GC.GetAllocatedBytesForCurrentThread();
            both = Feed(fuser, sensors, frames, output, from, to, 3u);
            return GC.GetAllocatedBytesForCurrentThread() - before;
        }

        /// <summary>Each frame pair as it arrives, then the reference frame fused; returns how many fused frames had
        /// <paramref name="contributors"/> (0: any).</summary>
        private static int Feed(CoreFuser fuser, HubSensor[] sensors, List<BodyFrame>[] frames, FusedOutput output, int from, int to, uint contributors = 0u)
        {
            int count = 0;
            for (int i = from; i < to; i++)
            {
                long now = frames[1][i].Timestamp;
                fuser.Add(sensors[0], frames[0][i], now);
                fuser.Add(sensors[1], frames[1][i], now);
                while (fuser.TryTake(now, output))
                    if (contributors == 0u || output.Contributors == contributors)
                        count++;
            }
            return count;
        }
    }
}
