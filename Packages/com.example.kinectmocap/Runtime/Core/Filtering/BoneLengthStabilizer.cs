// Holds every segment of a body at its running median length, so one bad frame cannot stretch a bone.
using System;
using System.Numerics;
using System.Runtime.InteropServices;

namespace KinectMocap
{
    /// <summary>Segments are parent -> child pairs of the joint set. Each keeps the lengths of the
    /// last <see cref="Window"/> frames in which both ends were Tracked; <see cref="Step"/> then
    /// rescales every segment to its median along its current direction, root outwards, so a
    /// corrected joint carries its descendants with it. Segments whose current length is zero or
    /// not finite, or that have no samples yet, keep their own offset (they still follow their
    /// parent); NotTracked joints are not moved. One instance per person; not thread-safe;
    /// allocates only in the constructor.</summary>
    public sealed class BoneLengthStabilizer
    {
        /// <summary>About two seconds at 30 Hz: long enough to outvote a burst of bad frames, short
        /// enough to follow a second person stepping into the same tracking slot.</summary>
        public const int DefaultWindow = 61;

        private ulong _trackingId;
        private bool _hasBody;

        // Every segment's running median in one block, a lane per segment (joint j at lane _lane[j], -1 for a root),
        // lanes rounded up to whole SIMD vectors. _sorted holds Window + 1 rows of lanes: row i is each segment's
        // i-th smallest sample, +inf where it has fewer, and the last row +inf. _ring is each lane's samples in
        // arrival order ([slot * lanes + lane]: segments usually record together, so one frame's slots share lines).
        // _oldest and _value are this frame's sample leaving and arriving per lane, both +inf where a segment records
        // nothing.
        private readonly int[] _lane;
        private readonly int _lanes;
        private readonly bool _vectorized;
        private readonly float[] _sorted;
        private readonly float[] _ring;
        private readonly int[] _next;
        private readonly int[] _count;
        private readonly float[] _oldest;
        private readonly float[] _value;
        // By lane: the segment's child and parent joints; lanes in parents-first order; this frame's offsets
        // (child - parent, metres) and lengths, 0 in padding lanes.
        private readonly int[] _laneJoint;
        private readonly int[] _laneParent;
        private readonly int[] _orderLane;
        // By place in that order: the lane's child and parent joints (one lookup, not two, on the placement chain).
        private readonly int[] _orderJoint;
        private readonly int[] _orderParent;
        private readonly float[] _dx;
        private readonly float[] _dy;
        private readonly float[] _dz;
        private readonly float[] _length;
        private readonly float[] _median;
        private readonly bool[] _place;

        public BoneLengthStabilizer(JointSet jointSet, int window = DefaultWindow)
            : this(jointSet, window, Vector.IsHardwareAccelerated)
        {
        }

        /// <param name="vectorized">The row sweep a vector of segments at a time (true) or a segment at a time
        /// (Unity's Mono and IL2CPP run Vector&lt;T&gt; in software); tests run both.</param>
        internal BoneLengthStabilizer(JointSet jointSet, int window, bool vectorized)
        {
            if (jointSet == null)
                throw new ArgumentNullException(nameof(jointSet));
            if (window < 1)
                throw new ArgumentOutOfRangeException(nameof(window), window, "window must hold at least one frame");
            Window = window;
            _vectorized = vectorized;
            _lane = new int[jointSet.Count];
            int segments = 0;
            for (int j = 0; j < jointSet.Count; j++)
                _lane[j] = jointSet.GetParent(j) >= 0 ? segments++ : -1;
            int width = Vector<float>.Count;
            _lanes = Math.Max(1, (segments + width - 1) / width) * width;
            _laneJoint = new int[segments];
            _laneParent = new int[segments];
            for (int j = 0; j < jointSet.Count; j++)
                if (_lane[j] >= 0)
                {
                    _laneJoint[_lane[j]] = j;
                    _laneParent[_lane[j]] = jointSet.GetParent(j);
                }
            _orderLane = new int[segments];
            int at = 0;
            for (int k = 0; k < jointSet.Count; k++)
            {
                int j = jointSet.TopologicalOrder[k];
                if (_lane[j] >= 0)
                    _orderLane[at++] = _lane[j];
            }
            _orderJoint = new int[segments];
            _orderParent = new int[segments];
            for (int k = 0; k < segments; k++)
            {
                _orderJoint[k] = _laneJoint[_orderLane[k]];
                _orderParent[k] = _laneParent[_orderLane[k]];
            }
            _dx = new float[_lanes];
            _dy = new float[_lanes];
            _dz = new float[_lanes];
            _length = new float[_lanes];
            _median = new float[_lanes];
            _place = new bool[_lanes];
            _sorted = new float[(window + 1) * _lanes];
            _ring = new float[window * _lanes];
            _next = new int[_lanes];
            _count = new int[_lanes];
            _oldest = new float[_lanes];
            _value = new float[_lanes];
            for (int l = 0; l < _lanes; l++)
            {
                _oldest[l] = float.PositiveInfinity;
                _value[l] = float.PositiveInfinity;
            }
            Reset();
        }

        public int Window { get; }

        /// <summary>The median length in metres of the segment ending at <paramref name="joint"/>; 0
        /// for the root or before any Tracked sample.</summary>
        public float MedianLength(int joint) => _lane[joint] < 0 ? 0f : MedianOf(_lane[joint]);

        /// <summary>How many samples the segment ending at <paramref name="joint"/> holds.</summary>
        public int SampleCount(int joint) => _lane[joint] < 0 ? 0 : _count[_lane[joint]];

        public void Reset()
        {
            for (int i = 0; i < _sorted.Length; i++)
                _sorted[i] = float.PositiveInfinity;
            Array.Clear(_next, 0, _next.Length);
            Array.Clear(_count, 0, _count.Length);
            _hasBody = false;
            _trackingId = 0;
        }

        /// <summary>Records this frame's Tracked lengths, then corrects <paramref name="body"/> in place.
        /// A different tracking id forgets all lengths first.</summary>
        public void Step(Body body)
        {
            if (body == null)
                throw new ArgumentNullException(nameof(body));
            if (!_hasBody || body.TrackingId != _trackingId)
            {
                Reset();
                _trackingId = body.TrackingId;
                _hasBody = true;
            }
            var positions = body.Positions;
            var states = body.States;
            var laneJoint = _laneJoint;
            var laneParent = _laneParent;
            var dx = _dx;
            var dy = _dy;
            var dz = _dz;
            var length = _length;
            var oldest = _oldest;
            var value = _value;
            int segments = laneJoint.Length;
            int window = Window;

            // Step 1, a segment at a time: its offset (child - parent) as three rows of floats (padding lanes stay 0) and
            // its length, (x² + y²) + z² rounded as Vector3.Length rounds it (so a sample is the length the caller
            // measures); whether its joint gets placed (not NotTracked, a finite offset: a finite one whose length
            // overflows is placed unscaled); and the sample it records (both ends Tracked, a length > 0 and finite) put
            // into its ring and staged for the sweep with the sample it replaces (+inf while a window fills: the first
            // padding row goes instead). One loop, so the ring's row (last touched a window ago) is asked for early.
            var ring = _ring;
            var next = _next;
            var count = _count;
            var place = _place;
            int lanes = _lanes;
            // Whether every segment now holds the same number of samples (the usual case once the windows fill): the
            // medians are then whole rows of the sorted block.
            bool uniform = segments == lanes;
            for (int l = 0; l < segments; l++)
            {
                int child = laneJoint[l], parent = laneParent[l];
                var offset = positions[child] - positions[parent];
                float ox = offset.X, oy = offset.Y, oz = offset.Z;
                float square = ox * ox + oy * oy + oz * oz;
                float d = MathF.Sqrt(square);
                dx[l] = ox;
                dy[l] = oy;
                dz[l] = oz;
                length[l] = d;
                var state = states[child];
                place[l] = state != JointTrackingState.NotTracked && Rotations.IsFinite(offset);
                float o = float.PositiveInfinity, v = float.PositiveInfinity;
                int n = count[l];
                // The length's square decides (the same test: the square root keeps > 0 and < +inf), so the branch
                // need not wait for the root.
                if (square > 0f && square < float.PositiveInfinity && state == JointTrackingState.Tracked
                    && states[parent] == JointTrackingState.Tracked)
                {
                    int at = next[l];
                    int slot = at * lanes + l;
                    if (n == window)
                        o = ring[slot];
                    else
                        count[l] = ++n;
                    v = d;
                    ring[slot] = d;
                    next[l] = at + 1 == window ? 0 : at + 1;
                }
                uniform &= n == count[0];
                oldest[l] = o;
                value[l] = v;
            }

            // Step 2: every segment's sorted samples updated at once (the sweep, below).
            if (_vectorized)
                SweepVectors();
            else
                SweepLanes();

            // Step 3: each offset scaled to its median where it was measured (> 0, finite) and there are samples;
            // a finite zero-length or overflowing offset, or a segment without samples, is kept as it is.
            var sorted = _sorted;
            var median = _median;
            if (uniform && _vectorized)
            {
                // The same count everywhere: the medians are row n / 2 (or the mean of rows n / 2 - 1 and n / 2), read
                // a vector at a time as the sweep just wrote them (lane by lane, the loads wait on those stores).
                int n = count[0];
                var s = MemoryMarshal.Cast<float, Vector<float>>(sorted.AsSpan());
                var m = MemoryMarshal.Cast<float, Vector<float>>(median.AsSpan());
                int groups = m.Length;
                int mid = (n >> 1) * groups;
                if (n == 0)
                    for (int g = 0; g < groups; g++)
                        m[g] = Vector<float>.Zero;
                else if ((n & 1) == 1)
                    for (int g = 0; g < groups; g++)
                        m[g] = s[mid + g];
                else
                {
                    var half = new Vector<float>(0.5f);
                    for (int g = 0; g < groups; g++)
                        m[g] = half * (s[mid - groups + g] + s[mid + g]);
                }
            }
            else
                for (int l = 0; l < segments; l++)
                {
                    int n = count[l];
                    int mid = (n >> 1) * lanes + l;
                    median[l] = n == 0 ? 0f : (n & 1) == 1 ? sorted[mid] : 0.5f * (sorted[mid - lanes] + sorted[mid]);
                }
            if (_vectorized)
            {
                var x = MemoryMarshal.Cast<float, Vector<float>>(dx.AsSpan());
                var y = MemoryMarshal.Cast<float, Vector<float>>(dy.AsSpan());
                var z = MemoryMarshal.Cast<float, Vector<float>>(dz.AsSpan());
                var d = MemoryMarshal.Cast<float, Vector<float>>(length.AsSpan());
                var m = MemoryMarshal.Cast<float, Vector<float>>(median.AsSpan());
                var infinity = new Vector<float>(float.PositiveInfinity);
                for (int g = 0; g < d.Length; g++)
                {
                    var dg = d[g];
                    var mg = m[g];
                    var scaled = Vector.BitwiseAnd(Vector.BitwiseAnd(Vector.GreaterThan(dg, Vector<float>.Zero), Vector.LessThan(dg, infinity)),
                        Vector.GreaterThan(mg, Vector<float>.Zero));
                    var scale = Vector.ConditionalSelect(scaled, mg / dg, Vector<float>.One);
                    x[g] *= scale;
                    y[g] *= scale;
                    z[g] *= scale;
                }
            }
            else
                for (int l = 0; l < segments; l++)
                {
                    float d = length[l];
                    if (d > 0f && d < float.PositiveInfinity && median[l] > 0f)
                    {
                        float scale = median[l] / d;
                        dx[l] *= scale;
                        dy[l] *= scale;
                        dz[l] *= scale;
                    }
                }

            // Step 4, parents first: each placed joint at its parent's corrected position plus its scaled offset.
            var orderLane = _orderLane;
            var orderJoint = _orderJoint;
            var orderParent = _orderParent;
            for (int k = 0; k < orderLane.Length; k++)
            {
                int l = orderLane[k];
                if (place[l])
                    positions[orderJoint[k]] = positions[orderParent[k]] + new Vector3(dx[l], dy[l], dz[l]);
            }
        }

        // The sweep, per lane, with s the old sorted column, o the sample leaving and v the one arriving: without o
        // the column is A[i] = s[i] < o ? s[i] : s[i + 1] (the first copy of o goes), and with v inserted it is
        // R[i] = min(A[i], max(A[i - 1], v)) (A[-1] = -inf). Branch-free and the same work whatever the data, where
        // moving samples one by one cost about 110 ns per segment on noisy lengths (mispredicted loop exits and
        // dependent searches). o = v = +inf leaves a column as it is. Rows are rewritten in place from the bottom,
        // row i from old rows i and i + 1 (row i + 1 read before row i is written, and kept for the next step) and
        // A[i - 1] carried from the step before.

        private void SweepVectors()
        {
            // As 32-bit integers: positive floats and +inf order as their bit patterns do (and -inf below them all),
            // so integer min and max (one instruction each) replace compare-and-select pairs (Vector.Min/Max on
            // floats follow NaN and signed-zero rules and cost several more). Whole vectors (a row is whole vectors
            // wide): one bounds check per access, not the four of Vector<T>'s array constructor and CopyTo.
            var s = MemoryMarshal.Cast<float, Vector<int>>(_sorted.AsSpan());
            var oldest = MemoryMarshal.Cast<float, Vector<int>>(_oldest.AsSpan());
            var value = MemoryMarshal.Cast<float, Vector<int>>(_value.AsSpan());
            int groups = oldest.Length;
            int rows = Window;
            var minusInfinity = new Vector<int>(BitConverter.SingleToInt32Bits(float.NegativeInfinity));
            if (groups == 3)
            {
                // Kinect v2's 24 segments with 8-lane vectors: a row (96 bytes) at a time, so each cache line is
                // walked once, not once per vector.
                Vector<int> o0 = oldest[0], o1 = oldest[1], o2 = oldest[2];
                Vector<int> v0 = value[0], v1 = value[1], v2 = value[2];
                Vector<int> here0 = s[0], here1 = s[1], here2 = s[2];
                Vector<int> below0 = minusInfinity, below1 = minusInfinity, below2 = minusInfinity;
                for (int at = 0, end = rows * 3; at < end; at += 3)
                {
                    var above0 = s[at + 3];
                    var above1 = s[at + 4];
                    var above2 = s[at + 5];
                    var without0 = Vector.ConditionalSelect(Vector.LessThan(here0, o0), here0, above0);
                    var without1 = Vector.ConditionalSelect(Vector.LessThan(here1, o1), here1, above1);
                    var without2 = Vector.ConditionalSelect(Vector.LessThan(here2, o2), here2, above2);
                    s[at] = Vector.Min(without0, Vector.Max(below0, v0));
                    s[at + 1] = Vector.Min(without1, Vector.Max(below1, v1));
                    s[at + 2] = Vector.Min(without2, Vector.Max(below2, v2));
                    below0 = without0;
                    below1 = without1;
                    below2 = without2;
                    here0 = above0;
                    here1 = above1;
                    here2 = above2;
                }
                return;
            }
            for (int g = 0; g < groups; g++)
            {
                var o = oldest[g];
                var v = value[g];
                var here = s[g];
                var below = minusInfinity;
                for (int i = 0, at = g; i < rows; i++, at += groups)
                {
                    var above = s[at + groups];
                    var without = Vector.ConditionalSelect(Vector.LessThan(here, o), here, above);
                    s[at] = Vector.Min(without, Vector.Max(below, v));
                    below = without;
                    here = above;
                }
            }
        }

        private void SweepLanes()
        {
            var s = _sorted;
            int lanes = _lanes;
            int rows = Window;
            for (int l = 0; l < lanes; l++)
            {
                float o = _oldest[l], v = _value[l];
                if (v == float.PositiveInfinity)
                    continue;
                float here = s[l], below = float.NegativeInfinity;
                for (int i = 0, at = l; i < rows; i++, at += lanes)
                {
                    float above = s[at + lanes];
                    float without = here < o ? here : above;
                    float floor = v < below ? below : v;
                    s[at] = without < floor ? without : floor;
                    below = without;
                    here = above;
                }
            }
        }

        /// <summary>The median of lane <paramref name="l"/>'s samples (mean of the middle two for an even count); 0
        /// when empty.</summary>
        private float MedianOf(int l)
        {
            int n = _count[l];
            if (n == 0)
                return 0f;
            int mid = (n >> 1) * _lanes + l;
            return (n & 1) == 1 ? _sorted[mid] : 0.5f * (_sorted[mid - _lanes] + _sorted[mid]);
        }
    }
}
