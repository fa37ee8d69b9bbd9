// Holds every segment of a body at its running median length, so one bad frame cannot stretch a bone.
using System;
using System.Numerics;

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

        private readonly JointSet _jointSet;
        private readonly RunningMedian?[] _lengths;
        // The joint set's tables as arrays: read per joint per frame, where interface indexing costs.
        private readonly int[] _parents;
        private readonly int[] _order;
        private readonly Vector3[] _input = new Vector3[Body.MaxJoints];
        private readonly Vector3[] _shift = new Vector3[Body.MaxJoints];
        private readonly float[] _scale = new float[Body.MaxJoints];
        private ulong _trackingId;
        private bool _hasBody;

        public BoneLengthStabilizer(JointSet jointSet, int window = DefaultWindow)
        {
            _jointSet = jointSet ?? throw new ArgumentNullException(nameof(jointSet));
            if (window < 1)
                throw new ArgumentOutOfRangeException(nameof(window), window, "window must hold at least one frame");
            Window = window;
            _lengths = new RunningMedian?[jointSet.Count];
            _parents = new int[jointSet.Count];
            _order = new int[jointSet.Count];
            for (int j = 0; j < jointSet.Count; j++)
            {
                _parents[j] = jointSet.GetParent(j);
                _order[j] = jointSet.TopologicalOrder[j];
                if (_parents[j] >= 0)
                    _lengths[j] = new RunningMedian(window);
            }
        }

        public int Window { get; }

        /// <summary>The median length in metres of the segment ending at <paramref name="joint"/>; 0
        /// for the root or before any Tracked sample.</summary>
        public float MedianLength(int joint) => _lengths[joint]?.Median ?? 0f;

        /// <summary>How many samples the segment ending at <paramref name="joint"/> holds.</summary>
        public int SampleCount(int joint) => _lengths[joint]?.Count ?? 0;

        public void Reset()
        {
            foreach (var median in _lengths)
                median?.Clear();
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
            var input = _input;
            var shift = _shift;
            var parents = _parents;
            var order = _order;
            Array.Copy(positions, input, order.Length);

            // Pass 1 records each segment's length and keeps its scale (median / length; 1 keeps the offset, -1
            // leaves the joint alone). A segment's median depends only on its own samples, so any order will do.
            // No vector is live across the median's call: the calling convention saves no vector registers, and
            // a 12-byte spill reloaded as 16 bytes stalls store forwarding.
            var scale = _scale;
            for (int j = 0; j < parents.Length; j++)
            {
                int p = parents[j];
                var state = states[j];
                scale[j] = -1f;
                if (p < 0 || state == JointTrackingState.NotTracked)
                    continue;
                var offset = input[j] - input[p];
                float length = offset.Length();
                if (length > 0f && float.IsFinite(length))
                {
                    var median = _lengths[j]!;
                    float m = state == JointTrackingState.Tracked && states[p] == JointTrackingState.Tracked
                        ? median.Add(length)
                        : median.Median;
                    scale[j] = median.Count > 0 ? m / length : 1f;
                }
                else if (Rotations.IsFinite(offset))
                    scale[j] = 1f;
            }

            // Pass 2, parents first: each joint at its parent's corrected position plus its scaled offset.
            for (int k = 0; k < order.Length; k++)
            {
                int j = order[k];
                shift[j] = Vector3.Zero;
                float s = scale[j];
                if (s < 0f)
                    continue;
                int p = parents[j];
                var offset = input[j] - input[p];
                if (s != 1f)
                    offset *= s;
                var moved = input[p] + shift[p] + offset;
                shift[j] = moved - input[j];
                positions[j] = moved;
            }
        }
    }
}
