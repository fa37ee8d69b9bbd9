// The median of the last N samples, kept sorted incrementally so a step costs O(N) and allocates nothing.
using System;

namespace KinectMocap
{
    internal sealed class RunningMedian
    {
        private readonly float[] _ring;
        private readonly float[] _sorted;
        private int _next;
        private int _count;

        public RunningMedian(int window)
        {
            if (window < 1)
                throw new ArgumentOutOfRangeException(nameof(window), window, "median window must hold at least one sample");
            _ring = new float[window];
            _sorted = new float[window];
        }

        public int Count => _count;

        public int Window => _ring.Length;

        /// <summary>The median of the samples held (mean of the middle two for an even count); 0 when empty.</summary>
        public float Median
        {
            get
            {
                if (_count == 0)
                    return 0f;
                int mid = _count / 2;
                return (_count & 1) == 1 ? _sorted[mid] : 0.5f * (_sorted[mid - 1] + _sorted[mid]);
            }
        }

        public void Clear()
        {
            _next = 0;
            _count = 0;
        }

        /// <summary>Adds a finite sample, dropping the oldest once the window is full. A full window replaces the
        /// oldest sample in place: one search finds it, one finds the new sample's slot on the side it moves to,
        /// and only the samples between shift by one (on a steady signal, a third of the window on average).</summary>
        public void Add(float value)
        {
            var sorted = _sorted;
            int n = _count;
            if (n == _ring.Length)
            {
                int at = IndexOf(sorted, n, _ring[_next]);
                if (value > sorted[at])
                {
                    // Slots at+1 .. to-1 hold the samples below value: they move down one.
                    int to = UpperBound(sorted, at + 1, n, value);
                    new ReadOnlySpan<float>(sorted, at + 1, to - at - 1).CopyTo(new Span<float>(sorted, at, to - at - 1));
                    sorted[to - 1] = value;
                }
                else
                {
                    // Slots from .. at-1 hold the samples above value: they move up one.
                    int from = UpperBound(sorted, 0, at, value);
                    new ReadOnlySpan<float>(sorted, from, at - from).CopyTo(new Span<float>(sorted, from + 1, at - from));
                    sorted[from] = value;
                }
            }
            else
            {
                int i = UpperBound(sorted, 0, n, value);
                new ReadOnlySpan<float>(sorted, i, n - i).CopyTo(new Span<float>(sorted, i + 1, n - i));
                sorted[i] = value;
                _count = n + 1;
            }
            _ring[_next] = value;
            if (++_next == _ring.Length)
                _next = 0;
        }

        /// <summary>An index in [0, n) holding <paramref name="value"/>, which the window holds (equal samples are
        /// interchangeable, so any of them will do).</summary>
        private static int IndexOf(float[] sorted, int n, float value)
        {
            int lo = 0, hi = n - 1;
            while (lo < hi)
            {
                int mid = (lo + hi) >> 1;
                if (sorted[mid] < value)
                    lo = mid + 1;
                else
                    hi = mid;
            }
            return lo;
        }

        /// <summary>The first index in [lo, hi) whose sample is greater than <paramref name="value"/>, or hi.</summary>
        private static int UpperBound(float[] sorted, int lo, int hi, float value)
        {
            while (lo < hi)
            {
                int mid = (lo + hi) >> 1;
                if (sorted[mid] <= value)
                    lo = mid + 1;
                else
                    hi = mid;
            }
            return lo;
        }
    }
}
