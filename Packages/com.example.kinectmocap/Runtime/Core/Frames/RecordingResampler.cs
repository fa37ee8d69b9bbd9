// Puts a recording with dropped frames back on its nominal frame grid by linear interpolation.
using System;
using System.Collections.Generic;
using System.Globalization;
using System.Numerics;

namespace KinectMocap
{
    /// <summary>Frame k of the result sits at exactly <c>first + NominalRate.TicksOfFrame(k)</c>
    /// (100-ns ticks), for every k up to the nearest frame to the last timestamp. Each is made from
    /// the two recorded frames around that time: a body present in both (matched by tracking id)
    /// gets its joint positions interpolated linearly, each joint the weaker of the two tracking
    /// states and the lower confidence, orientations slerped; everything else (hand states, floor
    /// plane, bodies seen in only one of the two, NotTracked joints' positions) comes from the
    /// nearer frame. Times past the last recorded frame hold it. Allocates the new recording.</summary>
    public static class RecordingResampler
    {
        /// <summary>Whether <paramref name="recording"/> has gaps longer than 1.5 nominal intervals
        /// (see <see cref="BodyRecording.CountDroppedFrames"/>).</summary>
        public static bool HasDroppedFrames(BodyRecording recording) =>
            (recording ?? throw new ArgumentNullException(nameof(recording))).CountDroppedFrames() > 0;

        /// <summary>The longest gap between two recorded frames that is bridged by interpolation (seconds).
        /// A longer one is a pause, a clock jump or damage, not a dropped frame: the resampler refuses it,
        /// naming the frame after the gap, rather than invent seconds of motion.</summary>
        public const double MaxBridgedGapSeconds = 10;

        /// <summary>The resampled take may hold at most this many times the recorded frames, plus one
        /// longest bridged gap, so the work and memory stay bounded by the input's own length.</summary>
        public const int MaxGrowthFactor = 4;

        private const long MaxBridgedGapTicks = (long)(MaxBridgedGapSeconds * BodyFrame.TicksPerSecond);

        /// <summary>How many frames <see cref="Resample"/> returns: one per nominal interval from the
        /// first timestamp to the last (rounded to the nearest frame), plus one; 0 for no frames.</summary>
        /// <exception cref="MocapFormatException">The rate is outside <see cref="FrameRate.MinFileFramesPerSecond"/>..<see cref="FrameRate.MaxFileFramesPerSecond"/>,
        /// a gap is longer than <see cref="MaxBridgedGapSeconds"/>, or the result would exceed <see cref="MaxGrowthFactor"/>.</exception>
        public static int ResampledFrameCount(BodyRecording recording)
        {
            if (recording == null)
                throw new ArgumentNullException(nameof(recording));
            return ResampledFrameCount(new RecordingFrames(recording));
        }

        /// <summary><see cref="ResampledFrameCount(BodyRecording)"/> of any frame sequence (its timestamps only).</summary>
        internal static int ResampledFrameCount(IFrameSequence frames)
        {
            int n = frames.Count;
            if (n == 0)
                return 0;
            var rate = frames.NominalRate;
            if (!rate.IsWithinFileLimits)
                throw new MocapFormatException($"nominal rate {rate} fps is outside the {FrameRate.MinFileFramesPerSecond}..{FrameRate.MaxFileFramesPerSecond} fps the resampler accepts", frames.SourceName, field: "rate");
            for (int i = 1; i < n; i++)
            {
                long a = frames.Timestamp(i - 1), b = frames.Timestamp(i);
                // Unsigned difference: exact for any two longs with b > a, no overflow.
                if (b > a && unchecked((ulong)(b - a)) > (ulong)MaxBridgedGapTicks)
                    throw new MocapFormatException(
                        $"a gap of {(unchecked((ulong)(b - a)) / (double)BodyFrame.TicksPerSecond).ToString("0.###", CultureInfo.InvariantCulture)} s after frame {i - 1} is longer than the {MaxBridgedGapSeconds} s the resampler bridges (cut it out with 'kinectmocap trim')",
                        frames.SourceName, frame: i, field: "Timestamp");
            }
            // Every gap is at most 10 s, so the duration fits a long (BodyRecording.DurationTicks).
            long duration = n < 2 ? 0 : frames.Timestamp(n - 1) - frames.Timestamp(0);
            long last = rate.NearestFrame(duration);
            long allowed = (long)MaxGrowthFactor * n + (long)Math.Ceiling(MaxBridgedGapSeconds * rate.FramesPerSecond);
            if (last + 1 > allowed || last >= int.MaxValue)
                throw new MocapFormatException(
                    $"{n} recorded frames would become {last + 1} on the {rate} fps grid, more than {MaxGrowthFactor} times as many: most of the take is missing or its rate is wrong",
                    frames.SourceName, field: "rate");
            return (int)last + 1;
        }

        /// <summary>A new recording (same joint set, rate and source name) on the nominal grid.</summary>
        /// <exception cref="MocapFormatException">Timestamps do not increase, a frame has another joint set,
        /// or a limit of <see cref="ResampledFrameCount"/> is exceeded.</exception>
        public static BodyRecording Resample(BodyRecording recording)
        {
            if (recording == null)
                throw new ArgumentNullException(nameof(recording));
            var grid = Frames(recording);
            var result = new BodyRecording(recording.JointSet, recording.NominalRate, recording.SourceName);
            foreach (var frame in grid)
                result.AddFrame(frame.Timestamp).CopyFrom(frame);
            return result;
        }

        /// <summary>The frames <see cref="Resample"/> makes, one at a time in one reused frame (valid until
        /// the next is asked for), so a caller that keeps only part of each (the baker keeps one body) does
        /// not hold a resampled copy of the whole recording. Checks as Resample does, before the first frame.</summary>
        internal static IEnumerable<BodyFrame> Frames(BodyRecording recording)
        {
            if (recording == null)
                throw new ArgumentNullException(nameof(recording));
            return Frames(new RecordingFrames(recording));
        }

        /// <summary><see cref="Frames(BodyRecording)"/> of any frame sequence: each recorded frame is read once or
        /// twice (checked, then used), never held beyond the two around the grid time.</summary>
        internal static IEnumerable<BodyFrame> Frames(IFrameSequence frames)
        {
            var scratch = new BodyFrame(frames.JointSet, 1);
            for (int i = 0; i < frames.Count; i++)
            {
                var frame = frames.Get(i, scratch);
                if (frame.JointSet != frames.JointSet)
                    throw new MocapFormatException($"joint set {frame.JointSet} differs from the recording's {frames.JointSet}", frames.SourceName, frame: i, field: "JointSet");
                if (i > 0 && frames.Timestamp(i) <= frames.Timestamp(i - 1))
                    throw new MocapFormatException($"timestamp {frames.Timestamp(i)} does not follow the previous frame's {frames.Timestamp(i - 1)}", frames.SourceName, frame: i, field: "Timestamp");
            }
            int count = ResampledFrameCount(frames);
            return count == 0 ? Array.Empty<BodyFrame>() : Grid(frames, count);
        }

        private static IEnumerable<BodyFrame> Grid(IFrameSequence frames, int count)
        {
            var output = new BodyFrame(frames.JointSet, 1);
            // The recorded frames around the grid time: a (frame aAt) and b (frame aAt + 1, once needed), each
            // read into its own scratch; when the walk moves on by one, b becomes a.
            var scratch = new[] { new BodyFrame(frames.JointSet, 1), new BodyFrame(frames.JointSet, 1) };
            int aSlot = 0, aAt = -1, bAt = -1;
            BodyFrame? a = null, b = null;
            long first = frames.Timestamp(0);
            int before = 0;
            for (int k = 0; k < count; k++)
            {
                long t = first + frames.NominalRate.TicksOfFrame(k);
                while (before + 1 < frames.Count && frames.Timestamp(before + 1) <= t)
                    before++;
                if (aAt != before)
                {
                    if (bAt == before)
                    {
                        a = b;
                        aSlot = 1 - aSlot;
                    }
                    else
                        a = frames.Get(before, scratch[aSlot]);
                    aAt = before;
                    bAt = -1;
                }
                if (a!.Timestamp == t || before + 1 == frames.Count)
                    output.CopyFrom(a);
                else
                {
                    if (bAt != before + 1)
                    {
                        b = frames.Get(before + 1, scratch[1 - aSlot]);
                        bAt = before + 1;
                    }
                    double u = (double)(t - a.Timestamp) / (b!.Timestamp - a.Timestamp);
                    FrameInterpolator.Interpolate(a, b, (float)u, output);
                }
                output.Timestamp = t;
                yield return output;
            }
        }
    }
}
