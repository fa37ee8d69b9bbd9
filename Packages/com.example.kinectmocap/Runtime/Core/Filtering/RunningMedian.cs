// The median of the last N samples, kept sorted incrementally so a step allocates nothing.
using System;
using System.Numerics;

namespace KinectMocap
{
    /// <summary>The sorted samples sit at [1, 1 + Count) of a buffer with -inf before them and +inf after, padded
    /// to whole SIMD vectors. Where <see cref="Vector.IsHardwareAccelerated"/> (.NET), a step is branch-free
    /// vector work: two rank counts over all the samples find the oldest sample's slot and the new one's, then
    /// each slot between the two takes its left neighbour, itself, its right neighbour or the new sample, a
    /// vector at a time; moving samples one by one cost 100+ ns per step on noisy lengths (mispredicted loop
    /// exits and dependent searches). Elsewhere (Unity's Mono and IL2CPP run Vector&lt;T&gt; in software) the
    /// scalar in-place path below. Not thread-safe.</summary>
    internal sealed class RunningMedian
    {
        private static readonly Vector<int> LaneIndex = LaneIndices();
        private static readonly Vector<int> OneBit = new Vector<int>(1);
        private static readonly Vector<int> HighBit = new Vector<int>(1 << 8);

        private readonly float[] _ring;
        private readonly bool _vectorized;
        // Sample slots rounded up to whole vectors.
        private readonly int _slots;
        // The sorted samples at [1, 1 + _count), -inf at 0, +inf from there to _slots + 2.
        private readonly float[] _buffers;
        private int _next;
        private int _count;

        public RunningMedian(int window)
            : this(window, Vector.IsHardwareAccelerated)
        {
        }

        /// <param name="vectorized">The whole-order rebuild (true; windows up to 255) or the in-place scalar path;
        /// tests run both.</param>
        internal RunningMedian(int window, bool vectorized)
        {
            if (window < 1)
                throw new ArgumentOutOfRangeException(nameof(window), window, "median window must hold at least one sample");
            _ring = new float[window];
            // The vector path packs its two counts 8 bits each.
            _vectorized = vectorized && window <= 255;
            int lanes = Vector<float>.Count;
            _slots = (window + lanes - 1) / lanes * lanes;
            _buffers = new float[_slots + 2];
            Clear();
        }

        public int Count => _count;

        public int Window => _ring.Length;

        /// <summary>The median of the samples held (mean of the middle two for an even count); 0 when empty.</summary>
        public float Median
        {
            get
            {
                int n = _count;
                if (n == 0)
                    return 0f;
                int mid = 1 + n / 2;
                return (n & 1) == 1 ? _buffers[mid] : 0.5f * (_buffers[mid - 1] + _buffers[mid]);
            }
        }

        public void Clear()
        {
            _next = 0;
            _count = 0;
            _buffers[0] = float.NegativeInfinity;
            for (int i = 1; i < _buffers.Length; i++)
                _buffers[i] = float.PositiveInfinity;
        }

        /// <summary>Adds a finite sample, dropping the oldest once the window is full; returns the new
        /// <see cref="Median"/>.</summary>
        public float Add(float value)
        {
            if (_vectorized)
                return AddVectorized(value);
            AddScalar(value);
            return Median;
        }

        /// <summary>A window not yet full drops a +inf: the first padding slot, so the same rule inserts.</summary>
        private float AddVectorized(float value)
        {
            var ring = _ring;
            var buffer = _buffers;
            int next = _next;
            int n = _count;
            bool full = n == ring.Length;
            float oldest = full ? ring[next] : float.PositiveInfinity;
            int slots = _slots;
            int lanes = Vector<float>.Count;

            // a: the first slot holding the oldest sample (how many are less); the new sample goes where as many
            // of the others are less than it as of all the samples, less the oldest if it was one of them. Both
            // counts in one sum, the second from bit 8.
            var vOldest = new Vector<float>(oldest);
            var vValue = new Vector<float>(value);
            var counts = Vector<int>.Zero;
            for (int i = 0; i < slots; i += lanes)
            {
                var x = new Vector<float>(buffer, 1 + i);
                counts += (Vector.LessThan(x, vOldest) & OneBit) | (Vector.LessThan(x, vValue) & HighBit);
            }
            int both = Vector.Dot(counts, Vector<int>.One);
            int a = both & 0xFF;
            int p = (both >> 8) - (oldest < value ? 1 : 0);
            if (!full)
                n++;
            _count = n;
            ring[next] = value;
            _next = next + 1 == ring.Length ? 0 : next + 1;

            // The median by the rule below, read before the order changes.
            int mid = n >> 1;
            float median = NewOrderAt(buffer, mid, a, p, value);
            if ((n & 1) == 0)
                median = 0.5f * (NewOrderAt(buffer, mid - 1, a, p, value) + median);

            // Slot i of the new order: below p the old order without slot a (s[i], or s[i + 1] from a on); at p the
            // new sample; above p the same shifted right by one (s[i - 1] up to a, then s[i]). Only the vectors from
            // slot min(a, p) to max(a, p) change. In place, they are rewritten from a towards p, reading s[i] and the
            // neighbour on p's side (the only one used: i >= a below p when a < p, i <= a above p when a > p), so no
            // vector reads a slot already rewritten, nor one half-covered by the store just made.
            // Arithmetic rather than branches: which way the new sample went is a coin toss on noisy data.
            int up = a <= p ? 1 : 0;
            int lo = (up * a + (1 - up) * p) / lanes, hi = (up * p + (1 - up) * a) / lanes;
            int blocks = hi - lo + 1;
            int first = (hi - up * (hi - lo)) * lanes;
            int stride = (2 * up - 1) * lanes;
            int side = 2 * up;
            var va = new Vector<int>(a);
            var vp = new Vector<int>(p);
            var index = LaneIndex + new Vector<int>(first);
            var step = new Vector<int>(stride);
            for (int k = 0, i = first; k < blocks; k++, i += stride)
            {
                var here = new Vector<float>(buffer, i + 1);
                var neighbour = new Vector<float>(buffer, i + side);
                var below = Vector.ConditionalSelect(Vector.LessThan(index, va), here, neighbour);
                var above = Vector.ConditionalSelect(Vector.GreaterThan(index, va), here, neighbour);
                var result = Vector.ConditionalSelect(Vector.LessThan(index, vp), below,
                    Vector.ConditionalSelect(Vector.Equals(index, vp), vValue, above));
                result.CopyTo(buffer, i + 1);
                index += step;
            }
            return median;
        }

        /// <summary>Slot <paramref name="i"/> of the new order, read from the old one.</summary>
        private static float NewOrderAt(float[] buffer, int i, int a, int p, float value)
        {
            // Branch-free (as the sweep): whether the median slot is below p is a coin toss on noisy data.
            int belowP = i < p ? 1 : 0;
            int shift = belowP * (i >= a ? 1 : 0) - (1 - belowP) * (i <= a ? 1 : 0);
            float x = buffer[1 + i + shift];
            return i == p ? value : x;
        }

        /// <summary>In place: a full window's oldest sample goes (the copy of it nearest the new sample's slot), and
        /// only the samples strictly between the two move by one (for independent samples a third of the window on
        /// average; none when the new sample equals the oldest or a neighbour of it).</summary>
        private void AddScalar(float value)
        {
            var sorted = _buffers;
            var ring = _ring;
            int n = _count;
            int next = _next;
            // Samples at [1, end).
            int end = n + 1;
            if (n == ring.Length)
            {
                float oldest = ring[next];
                if (value > oldest)
                {
                    int at = UpperBound(sorted, 1, end, oldest) - 1;
                    int to = LowerBound(sorted, at + 1, end, value);
                    for (int i = at; i < to - 1; i++)
                        sorted[i] = sorted[i + 1];
                    sorted[to - 1] = value;
                }
                else if (value < oldest)
                {
                    int at = LowerBound(sorted, 1, end, oldest);
                    int from = UpperBound(sorted, 1, at, value);
                    for (int i = at; i > from; i--)
                        sorted[i] = sorted[i - 1];
                    sorted[from] = value;
                }
            }
            else
            {
                int at = UpperBound(sorted, 1, end, value);
                for (int i = end; i > at; i--)
                    sorted[i] = sorted[i - 1];
                sorted[at] = value;
                _count = n + 1;
            }
            ring[next] = value;
            _next = next + 1 == ring.Length ? 0 : next + 1;
        }

        private static Vector<int> LaneIndices()
        {
            var lanes = new int[Vector<int>.Count];
            for (int i = 0; i < lanes.Length; i++)
                lanes[i] = i;
            return new Vector<int>(lanes);
        }

        // Branch-free halving (the compiler emits a conditional move): the samples of one segment are often
        // within an ulp of each other, so a branch on the comparison would mispredict half the time.

        /// <summary>The first index in [lo, hi) whose sample is not less than <paramref name="value"/>, or hi.</summary>
        private static int LowerBound(float[] sorted, int lo, int hi, float value)
        {
            if (lo >= hi)
                return lo;
            int b = lo;
            for (int len = hi - lo; len > 1;)
            {
                int half = len >> 1;
                b = sorted[b + half] < value ? b + half : b;
                len -= half;
            }
            return sorted[b] < value ? b + 1 : b;
        }

        /// <summary>The first index in [lo, hi) whose sample is greater than <paramref name="value"/>, or hi.</summary>
        private static int UpperBound(float[] sorted, int lo, int hi, float value)
        {
            if (lo >= hi)
                return lo;
            int b = lo;
            for (int len = hi - lo; len > 1;)
            {
                int half = len >> 1;
                b = sorted[b + half] <= value ? b + half : b;
                len -= half;
            }
            return sorted[b] <= value ? b + 1 : b;
        }
    }
}
