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
        /// oldest sample in place: the copy of it nearest the new sample's slot goes, and only the samples strictly
        /// between the two move by one (for independent samples a third of the window on average; none when the
        /// new sample equals the oldest or a neighbour of it).</summary>
        public void Add(float value)
        {
            var sorted = _sorted;
            var ring = _ring;
            int n = _count;
            int next = _next;
            if (n == ring.Length)
            {
                float oldest = ring[next];
                if (value > oldest)
                {
                    int at = UpperBound(sorted, 0, n, oldest) - 1;
                    int to = LowerBound(sorted, at + 1, n, value);
                    for (int i = at; i < to - 1; i++)
                        sorted[i] = sorted[i + 1];
                    sorted[to - 1] = value;
                }
                else if (value < oldest)
                {
                    int at = LowerBound(sorted, 0, n, oldest);
                    int from = UpperBound(sorted, 0, at, value);
                    for (int i = at; i > from; i--)
                        sorted[i] = sorted[i - 1];
                    sorted[from] = value;
                }
            }
            else
            {
                int at = UpperBound(sorted, 0, n, value);
                for (int i = n; i > at; i--)
                    sorted[i] = sorted[i - 1];
                sorted[at] = value;
                _count = n + 1;
            }
            ring[next] = value;
            _next = next + 1 == ring.Length ? 0 : next + 1;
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
