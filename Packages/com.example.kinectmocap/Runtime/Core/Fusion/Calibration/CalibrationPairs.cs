// Two recordings of one performance paired by time for calibration: for each frame of B the reference
// sensor A's body at the same instant, as flat per-joint arrays.
using System;
using System.Collections.Generic;
using System.Numerics;

namespace KinectMocap
{
    /// <summary>Joint k of pair f is at index f·25 + k. A joint's confidence is 0 where it is unusable (not
    /// Tracked, below the minimum confidence, not finite, or a hand tip or thumb, the SDK's least stable
    /// joints). Capture-space metres of each sensor.</summary>
    internal sealed class CalibrationPairs
    {
        public const int Joints = 25;

        private static readonly int[] s_opposite = BuildOpposite();

        private readonly List<Vector3> _a = new List<Vector3>();
        private readonly List<Vector3> _b = new List<Vector3>();
        private readonly List<float> _confA = new List<float>();
        private readonly List<float> _confB = new List<float>();

        public int Count { get; private set; }

        /// <summary>B frames that had a body (paired or not).</summary>
        public int FramesWithBody { get; private set; }

        public Vector3[] A { get; private set; } = Array.Empty<Vector3>();

        public Vector3[] B { get; private set; } = Array.Empty<Vector3>();

        public float[] ConfidenceA { get; private set; } = Array.Empty<float>();

        public float[] ConfidenceB { get; private set; } = Array.Empty<float>();

        /// <summary>The Kinect v2 joint on the other side (the SDK's back-view label swap); centre joints map to themselves.</summary>
        public static int Opposite(int joint) => s_opposite[joint];

        /// <summary>Whether <paramref name="joint"/> takes part in calibration.</summary>
        public static bool IsUsed(int joint) => joint < (int)KinectV2Joint.HandTipLeft || joint > (int)KinectV2Joint.ThumbRight;

        /// <summary>Pairs each frame of <paramref name="other"/> with <paramref name="reference"/> at the same
        /// instant: B's clock reads <c>clock.ToSensor(a)</c> when A's reads a (<see cref="ClockModel"/>'s sign, B − A),
        /// so B's frame stamped t pairs with A at <c>clock.ToReference(t)</c>. Where two A frames bracket
        /// the instant with no drop between them (at most 1.5 nominal frames apart), A is interpolated to it;
        /// otherwise the nearest A frame is used if it lies within half a nominal A frame. In each frame the
        /// body with the most Tracked joints is used.</summary>
        public static CalibrationPairs Build(BodyRecording reference, BodyRecording other, ClockModel clock, float minConfidence, int minJoints)
        {
            var pairs = new CalibrationPairs();
            var aFrames = reference.Frames;
            int n = aFrames.Count;
            // Sorted copies of A's timestamps: a hand-built recording may be out of order.
            var times = new long[n];
            var order = new int[n];
            for (int i = 0; i < n; i++)
            {
                times[i] = aFrames[i].Timestamp;
                order[i] = i;
            }
            Array.Sort(times, order);
            var rate = reference.NominalRate;
            double interval = rate.Numerator > 0 && rate.Denominator > 0
                ? (double)BodyFrame.TicksPerSecond * rate.Denominator / rate.Numerator
                : BodyFrame.TicksPerSecond / 30.0;
            double half = interval * 0.5;
            var scratch = new BodyFrame(JointSets.KinectV2);
            foreach (var bFrame in other.Frames)
            {
                var bBody = MostTracked(bFrame);
                if (bBody == null)
                    continue;
                pairs.FramesWithBody++;
                if (n == 0)
                    continue;
                // Saturating: a garbage timestamp must not wrap around into the take.
                long t = Saturated(Math.Round(clock.ToReference(bFrame.Timestamp)));
                int hi = UpperBound(times, t);
                int lo = hi - 1;
                int nearest = lo < 0 ? hi : hi >= n ? lo : (t - times[lo] <= times[hi] - t ? lo : hi);
                bool bracketed = lo >= 0 && hi < n && times[hi] > times[lo] && times[hi] - times[lo] <= 1.5 * interval
                    && aFrames[order[lo]].JointSet.Count == Joints && aFrames[order[hi]].JointSet.Count == Joints;
                // Between two A frames with no drop between them the instant is always within reach (timestamp
                // jitter can stretch a gap so neither end is within half a nominal frame of its middle).
                if (!bracketed && Math.Abs((double)t - times[nearest]) > half)
                    continue;
                BodyFrame aFrame;
                if (bracketed)
                {
                    float u = (float)((double)(t - times[lo]) / (times[hi] - times[lo]));
                    FrameInterpolator.Interpolate(aFrames[order[lo]], aFrames[order[hi]], u, scratch);
                    aFrame = scratch;
                }
                else
                {
                    aFrame = aFrames[order[nearest]];
                }
                var aBody = MostTracked(aFrame);
                if (aBody != null)
                    pairs.Add(aBody, bBody, minConfidence, minJoints);
            }
            pairs.Seal();
            return pairs;
        }

        /// <summary>Paired frames [<paramref name="from"/>, <paramref name="from"/> + <paramref name="count"/>) as pairs of their own (copies).</summary>
        public CalibrationPairs Slice(int from, int count)
        {
            var slice = new CalibrationPairs { Count = count, FramesWithBody = count };
            int o = from * Joints, n = count * Joints;
            slice.A = new Vector3[n];
            slice.B = new Vector3[n];
            slice.ConfidenceA = new float[n];
            slice.ConfidenceB = new float[n];
            Array.Copy(A, o, slice.A, 0, n);
            Array.Copy(B, o, slice.B, 0, n);
            Array.Copy(ConfidenceA, o, slice.ConfidenceA, 0, n);
            Array.Copy(ConfidenceB, o, slice.ConfidenceB, 0, n);
            return slice;
        }

        private void Add(Body a, Body b, float minConfidence, int minJoints)
        {
            int start = _a.Count;
            int usable = 0;
            for (int k = 0; k < Joints; k++)
            {
                float ca = Usable(a, k, minConfidence);
                float cb = Usable(b, k, minConfidence);
                _a.Add(a.Positions[k]);
                _b.Add(b.Positions[k]);
                _confA.Add(ca);
                _confB.Add(cb);
                if (ca > 0f && (cb > 0f || Usable(b, s_opposite[k], minConfidence) > 0f))
                    usable++;
            }
            if (usable < minJoints)
            {
                _a.RemoveRange(start, Joints);
                _b.RemoveRange(start, Joints);
                _confA.RemoveRange(start, Joints);
                _confB.RemoveRange(start, Joints);
                return;
            }
            Count++;
        }

        private void Seal()
        {
            A = _a.ToArray();
            B = _b.ToArray();
            ConfidenceA = _confA.ToArray();
            ConfidenceB = _confB.ToArray();
        }

        /// <summary>The joint's confidence if it may be used, else 0.</summary>
        private static float Usable(Body body, int k, float minConfidence)
        {
            if (!IsUsed(k) || body.States[k] != JointTrackingState.Tracked)
                return 0f;
            float c = body.Confidences[k];
            if (!(c >= minConfidence) || !(c > 0f) || c > 1f || !Rotations.IsFinite(body.Positions[k]))
                return 0f;
            // Farther than any depth sensor sees: garbage, and it would swamp the weighted sums.
            return body.Positions[k].LengthSquared() < 100f * 100f ? c : 0f;
        }

        private static Body? MostTracked(BodyFrame frame)
        {
            Body? best = null;
            int bestCount = 0;
            if (frame.JointSet == null || frame.JointSet.Count != Joints)
                return null;
            int bodies = Math.Min(frame.BodyCount, frame.Bodies.Length);
            for (int i = 0; i < bodies; i++)
            {
                var body = frame.Bodies[i];
                if (!body.IsTracked)
                    continue;
                int count = 0;
                for (int k = 0; k < Joints; k++)
                    if (body.States[k] == JointTrackingState.Tracked)
                        count++;
                if (count > bestCount)
                {
                    best = body;
                    bestCount = count;
                }
            }
            return best;
        }

        /// <summary>The first index whose time is greater than t.</summary>
        private static int UpperBound(long[] times, long t)
        {
            int lo = 0, hi = times.Length;
            while (lo < hi)
            {
                int mid = (lo + hi) >> 1;
                if (times[mid] <= t)
                    lo = mid + 1;
                else
                    hi = mid;
            }
            return lo;
        }

        private static long Saturated(double ticks)
        {
            if (!(ticks > -9.2e18))
                return long.MinValue;
            return ticks < 9.2e18 ? (long)ticks : long.MaxValue;
        }

        private static int[] BuildOpposite()
        {
            var o = new int[Joints];
            for (int k = 0; k < Joints; k++)
                o[k] = (int)KinectV2Sides.Opposite((KinectV2Joint)k);
            return o;
        }
    }
}
