// One sensor's recording read at reference-clock instants: timestamps corrected by its clock model and
// joints interpolated between the two frames around each instant, never paired by arrival order.
using System;

namespace KinectMocap
{
    /// <summary>Samples a recording whose timestamps are on its sensor's clock at instants of the reference clock
    /// (100-ns ticks). Between two frames at most <see cref="MaxGapTicks"/> apart the joints are interpolated
    /// (<see cref="FrameInterpolator"/>; for Kinect v2 the far frame first takes the near frame's left/right
    /// labelling, so the SDK's relabelling at side-on is not blended), which also absorbs the up to half a frame by which two unsynchronised
    /// Kinect v2 sensors capture apart; across a longer gap, or more than half a nominal frame before the first
    /// frame or after the last, the sensor has nothing to say. An instant within <see cref="SnapTicks"/> of a
    /// frame reads that frame as recorded. Sequential instants cost O(1) (a cursor); any
    /// instant works. Allocation-free once the output frame has room for the bodies; not thread-safe.</summary>
    public sealed class AlignedStream
    {
        private readonly BodyRecording _recording;
        private readonly long _halfFrame;
        private readonly BodyFrame _relabelled;
        private int _cursor;

        public AlignedStream(BodyRecording recording, ClockModel clock)
        {
            _recording = recording ?? throw new ArgumentNullException(nameof(recording));
            Clock = clock;
            var rate = recording.NominalRate;
            long frame = rate.Numerator > 0 ? rate.TicksOfFrame(1) : BodyFrame.TicksPerSecond / 30;
            _halfFrame = Math.Max(1, frame / 2);
            _relabelled = new BodyFrame(recording.JointSet, 1);
            // A gap of up to three missing frames is bridged: Kinect v2 drops single frames and short bursts.
            MaxGapTicks = 4 * frame + frame / 2;
        }

        public BodyRecording Recording => _recording;

        public ClockModel Clock { get; }

        /// <summary>Longest gap between two frames (sensor ticks) that is interpolated across; default 4.5 frames.</summary>
        public long MaxGapTicks { get; set; }

        /// <summary>How close to a frame (sensor ticks) an instant reads that frame unchanged instead of a blend with
        /// its neighbour; default 0.1 ms (under 0.5 mm of travel at 5 m/s). A blend takes each joint's weaker
        /// tracking state, so without the snap a frame read at its own timestamp would borrow its neighbour's
        /// state — and the result would depend on whether the next frame exists yet: the hub fuses a reference
        /// frame as soon as it arrives, offline fusion with the whole recording at hand.</summary>
        /// <exception cref="ArgumentOutOfRangeException">Negative, or more than half a nominal frame (an instant
        /// that far from every frame reads nothing).</exception>
        public long SnapTicks
        {
            get => _snapTicks;
            set
            {
                if (value < 0 || value > _halfFrame)
                    throw new ArgumentOutOfRangeException(nameof(value), value, $"the snap must be 0 to half a frame ({_halfFrame} ticks)");
                _snapTicks = value;
            }
        }

        private long _snapTicks = DefaultSnapTicks;

        /// <summary>0.1 ms.</summary>
        public const long DefaultSnapTicks = 1_000;

        /// <summary>Reference time of the first and last frame (ticks); 0 for an empty recording.</summary>
        public long FirstReferenceTicks => _recording.Frames.Count == 0 ? 0 : (long)Math.Round(Clock.ToReference(_recording.Frames[0].Timestamp));

        public long LastReferenceTicks => _recording.Frames.Count == 0 ? 0 : (long)Math.Round(Clock.ToReference(_recording.Frames[_recording.Frames.Count - 1].Timestamp));

        /// <summary>The recorded frame the last <see cref="TrySample"/> read or lies nearest (unchanged: sensor clock,
        /// capture space, labels as recorded), or null when it returned false. Noise is measured on these: a
        /// blend of two frames hides part of their noise (<see cref="MeasuredNoise"/>).</summary>
        public BodyFrame? Recorded { get; private set; }

        /// <summary>How much of a recorded frame's white-noise variance the last <see cref="TrySample"/> kept: 1 for a
        /// frame read unchanged, (1 − u)² + u² for a blend at u between two (1/2 at the midpoint), so weighted fusion
        /// can weigh a blended sample by what it really is.</summary>
        public float BlendVariance { get; private set; } = 1f;

        /// <summary>Fills <paramref name="output"/> with the sensor's view at reference time
        /// <paramref name="referenceTicks"/> (its Timestamp set to that time) and returns true, or returns false
        /// when the sensor has no frame near enough.</summary>
        public bool TrySample(long referenceTicks, BodyFrame output)
        {
            var frames = _recording.Frames;
            int n = frames.Count;
            Recorded = null;
            BlendVariance = 1f;
            if (n == 0)
                return false;
            double s = Clock.ToSensor(referenceTicks);
            if (s <= frames[0].Timestamp)
                return Nearest(frames[0], s, referenceTicks, output);
            if (s >= frames[n - 1].Timestamp)
                return Nearest(frames[n - 1], s, referenceTicks, output);
            int i = Locate(s);
            var a = frames[i];
            var b = frames[i + 1];
            if (s - a.Timestamp <= SnapTicks)
                return Nearest(a, s, referenceTicks, output);
            if (b.Timestamp - s <= SnapTicks)
                return Nearest(b, s, referenceTicks, output);
            long gap = b.Timestamp - a.Timestamp;
            if (gap > MaxGapTicks)
            {
                var near = s - a.Timestamp <= b.Timestamp - s ? a : b;
                return Nearest(near, s, referenceTicks, output);
            }
            float u = (float)((s - a.Timestamp) / gap);
            Recorded = u < 0.5f ? a : b;
            BlendVariance = (1f - u) * (1f - u) + u * u;
            if (_recording.JointSet == JointSets.KinectV2)
            {
                // The SDK relabels a turning person at side-on; blending across that would put both hands
                // between the two. The far frame takes the near frame's labelling first.
                if (u < 0.5f)
                    b = MatchSides(a, b);
                else
                    a = MatchSides(b, a);
            }
            FrameInterpolator.Interpolate(a, b, u, output);
            output.Timestamp = referenceTicks;
            return true;
        }

        /// <summary><paramref name="far"/>, or a copy of it with the bodies whose labels continue the same body of
        /// <paramref name="near"/> better swapped, swapped.</summary>
        private BodyFrame MatchSides(BodyFrame near, BodyFrame far)
        {
            bool copied = false;
            for (int i = 0; i < far.BodyCount; i++)
            {
                var other = near.FindBody(far.Bodies[i].TrackingId);
                if (other == null || !(SideContinuity.Evidence(far.Bodies[i], other.Positions) < 0f))
                    continue;
                if (!copied)
                {
                    _relabelled.CopyFrom(far);
                    copied = true;
                }
                KinectV2Sides.SwapLabels(_relabelled.Bodies[i]);
            }
            return copied ? _relabelled : far;
        }

        /// <summary>The index i with frames[i].Timestamp &lt;= s &lt; frames[i + 1].Timestamp, for s inside the recording.</summary>
        private int Locate(double s)
        {
            var frames = _recording.Frames;
            int n = frames.Count;
            if (_cursor < 0 || _cursor >= n - 1)
                _cursor = 0;
            if (frames[_cursor].Timestamp <= s)
            {
                // Forward steps for the usual monotonic sweep; a long jump falls back to bisection.
                for (int step = 0; step < 8; step++)
                {
                    if (s < frames[_cursor + 1].Timestamp)
                        return _cursor;
                    _cursor++;
                }
            }
            int lo = 0, hi = n - 1;
            while (hi - lo > 1)
            {
                int mid = (lo + hi) >> 1;
                if (frames[mid].Timestamp <= s)
                    lo = mid;
                else
                    hi = mid;
            }
            _cursor = lo;
            return lo;
        }

        private bool Nearest(BodyFrame frame, double s, long referenceTicks, BodyFrame output)
        {
            if (Math.Abs(s - frame.Timestamp) > _halfFrame)
                return false;
            Recorded = frame;
            output.CopyFrom(frame);
            output.Timestamp = referenceTicks;
            return true;
        }
    }
}
