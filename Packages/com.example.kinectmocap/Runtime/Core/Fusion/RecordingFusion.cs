// Fuses whole recordings offline: aligns every sensor's stream to the reference clock and runs
// SensorFusion at each instant of an even output grid.
using System;
using System.Collections.Generic;

namespace KinectMocap
{
    public static class RecordingFusion
    {
        /// <summary>Fuses <paramref name="recordings"/> (sensor 0 is the reference) whose capture spaces map into
        /// the reference space by <paramref name="poses"/> and whose clocks read against the reference's as
        /// <paramref name="clocks"/> (null: all identity). The output grid runs at the reference's nominal rate
        /// from <paramref name="startTicks"/> (default: the earliest first frame of any sensor, reference clock)
        /// to the latest last frame; an instant at which no sensor has a frame is left out (a gap, as a drop).</summary>
        public static FusionRun Run(IReadOnlyList<BodyRecording> recordings, IReadOnlyList<RigidPose> poses, IReadOnlyList<ClockModel>? clocks,
            FusionPolicy policy, FusionSettings? settings = null, long? startTicks = null)
        {
            if (recordings == null)
                throw new ArgumentNullException(nameof(recordings));
            if (poses == null || poses.Count != recordings.Count)
                throw new ArgumentException("one pose per recording", nameof(poses));
            if (clocks != null && clocks.Count != recordings.Count)
                throw new ArgumentException("one clock per recording", nameof(clocks));
            int n = recordings.Count;
            var streams = new AlignedStream[n];
            var used = new ClockModel[n];
            var frames = new BodyFrame?[n];
            var storage = new BodyFrame[n];
            var recorded = new BodyFrame?[n];
            var blends = new float[n];
            long start = long.MaxValue, end = long.MinValue;
            for (int k = 0; k < n; k++)
            {
                var recording = recordings[k] ?? throw new ArgumentException($"recording {k} is null", nameof(recordings));
                used[k] = clocks?[k] ?? ClockModel.Identity;
                streams[k] = new AlignedStream(recording, used[k]);
                storage[k] = new BodyFrame(recording.JointSet);
                if (recording.Frames.Count == 0)
                    continue;
                start = Math.Min(start, streams[k].FirstReferenceTicks);
                end = Math.Max(end, streams[k].LastReferenceTicks);
            }
            var rate = recordings[0].NominalRate;
            var output = new BodyRecording(recordings[0].JointSet, rate, "fused " + string.Join(" + ", Names(recordings)));
            var contributors = new List<uint>();
            var joints = new long[n];
            long total = 0;
            int silent = 0;
            if (start == long.MaxValue)
                return new FusionRun(output, contributors, new double[n], 0, used);
            if (startTicks.HasValue)
                start = startTicks.Value;
            var fusion = new SensorFusion(poses, policy, settings);
            var fused = new FusedFrame(recordings[0].JointSet);
            int count = recordings[0].JointSet.Count;
            for (long i = 0; ; i++)
            {
                long t = start + rate.TicksOfFrame(i);
                if (t > end)
                    break;
                bool any = false;
                for (int k = 0; k < n; k++)
                {
                    frames[k] = streams[k].TrySample(t, storage[k]) ? storage[k] : null;
                    recorded[k] = streams[k].Recorded;
                    blends[k] = streams[k].BlendVariance;
                    any |= frames[k] != null;
                }
                if (!any)
                {
                    silent++;
                    continue;
                }
                fusion.Fuse(frames, recorded, blends, t, fused);
                output.Frames.Add(fused.Frame.Clone());
                contributors.Add(fused.FrameContributors);
                for (int b = 0; b < fused.Frame.BodyCount; b++)
                    for (int j = 0; j < count; j++)
                    {
                        uint mask = fused.JointContributors(b, j);
                        if (mask == 0)
                            continue;
                        total++;
                        for (int k = 0; k < n; k++)
                            if ((mask & (1u << k)) != 0)
                                joints[k]++;
                    }
            }
            var shares = new double[n];
            for (int k = 0; k < n; k++)
                shares[k] = total > 0 ? (double)joints[k] / total : 0.0;
            return new FusionRun(output, contributors, shares, silent, used);
        }

        private static IEnumerable<string> Names(IReadOnlyList<BodyRecording> recordings)
        {
            foreach (var r in recordings)
                yield return string.IsNullOrEmpty(r.SourceName) ? "(unnamed)" : r.SourceName;
        }
    }
}
