// A running estimate of how noisy each sensor's view of one fused person is, per view (front, side, back), from
// how jerky its joints are beyond the motion the other sensors see too, so weighted fusion can weigh by inverse variance.
using System;
using System.Numerics;

namespace KinectMocap
{
    /// <summary>Per sensor and frame: the second difference d = x(t) − 2x(t−1) + x(t−2) of its Tracked limb joints
    /// (shoulders, elbows, wrists, knees, ankles; reference space, labels as fused). For sensors k and o watching
    /// the same motion with independent noise, E[d_k · (d_k − d_o)] = E|e_k|², sensor k's own noise term (6 × its
    /// per-axis variance summed over the axes, for white noise): the motion cancels frame by frame. Each frame's
    /// sample (the mean over the joints both sensors tracked, against the mean of the other sensors) is filed by
    /// the view it was taken from: the cosine between the person's facing and the direction to the sensor, in
    /// five bins (−1, −0.5, 0, 0.5, 1; a sample is shared between the two nearest), each an exponentially weighted
    /// mean over about <see cref="Memory"/> samples, so noise that grows side-on or from behind is followed frame
    /// by frame as the person turns, and equal noise measures equal at every view.
    /// Measured on each sensor's recorded frames, each once (<see cref="Observe"/> skips a frame it has seen): a
    /// frame interpolated between two has a second difference of as little as 1/6 of a recorded frame's variance
    /// (at the midpoint), so a sensor read between its frames would look up to six times quieter than it is. A
    /// frame more than 1.5 steps after the last (a drop) restarts the sensor's differences, as does a miss.
    /// Per joint, |d|² and d_k · d_o are clamped at (25 cm)² so a glitch or relabelling counts as one bad frame.
    /// Allocation-free after construction; not thread-safe.</summary>
    internal sealed class MeasuredNoise
    {
        /// <summary>Samples (shared between bins, so a bin's weight) a view bin needs before its estimate is used.</summary>
        public const int WarmFrames = 15;

        /// <summary>A bin's estimate averages over about this many of its samples (10 s at 30 Hz facing one way).</summary>
        public const float Memory = 300f;

        /// <summary>Frames of near and far joints the distance share needs before it is used.</summary>
        public const int ShareFrames = 90;

        private const int Bins = 5;
        // (25 cm)²: far above a noisy back view's |d|² (σ 4.5 cm per axis gives 18σ² = (19 cm)² on average), far below a
        // relabelling's jump. (10 cm)² clipped such a view's noise to a third of what it is.
        private const float ClampSquared = 0.0625f;
        // No estimate below (0.4 mm per axis)² × 18: a noise-free sensor weighs a lot, never infinitely.
        private const float MinimumNoise = 3e-6f;

        private static readonly int[] s_joints =
        {
            (int)KinectV2Joint.ShoulderLeft, (int)KinectV2Joint.ShoulderRight, (int)KinectV2Joint.ElbowLeft, (int)KinectV2Joint.ElbowRight,
            (int)KinectV2Joint.WristLeft, (int)KinectV2Joint.WristRight, (int)KinectV2Joint.KneeLeft, (int)KinectV2Joint.KneeRight,
            (int)KinectV2Joint.AnkleLeft, (int)KinectV2Joint.AnkleRight,
        };

        private readonly int _sensors;
        private readonly Vector3[][] _last;
        private readonly Vector3[][] _beforeLast;
        // This frame's second differences (NaN: none), per sensor and limb joint.
        private readonly Vector3[][] _d;
        private readonly bool[] _observed;
        private readonly float[] _view;
        // This frame's distance weight per sensor and limb joint.
        private readonly float[][] _scale;
        // Per sensor, for the distance share: running means of the noise of the joints nearer and farther than the
        // body's middle this frame (as at the middle's distance) and of their distance weight over the middle's;
        // the share they give (1 until measured).
        private readonly float[] _shareWeight;
        private readonly float[] _nearNoise;
        private readonly float[] _farNoise;
        private readonly float[] _nearRatio;
        private readonly float[] _farRatio;
        private readonly float[] _share;
        private readonly int[] _run;
        // Each sensor's last observed frame's timestamp and the step before it (its clock's ticks).
        private readonly long[] _lastTicks;
        private readonly long[] _step;
        // Per sensor and view bin, [k * Bins + b]: the weight of the samples and their weighted mean (m²).
        private readonly float[] _binWeight;
        private readonly float[] _binNoise;
        // Per sensor, all views together: the same, for Precision(sensor).
        private readonly float[] _weight;
        private readonly float[] _noise;

        public MeasuredNoise(int sensors)
        {
            _sensors = sensors;
            _last = new Vector3[sensors][];
            _beforeLast = new Vector3[sensors][];
            _d = new Vector3[sensors][];
            for (int k = 0; k < sensors; k++)
            {
                _last[k] = new Vector3[s_joints.Length];
                _beforeLast[k] = new Vector3[s_joints.Length];
                _d[k] = new Vector3[s_joints.Length];
            }
            _observed = new bool[sensors];
            _view = new float[sensors];
            _scale = new float[sensors][];
            for (int k = 0; k < sensors; k++)
                _scale[k] = new float[s_joints.Length];
            _shareWeight = new float[sensors];
            _nearNoise = new float[sensors];
            _farNoise = new float[sensors];
            _nearRatio = new float[sensors];
            _farRatio = new float[sensors];
            _share = new float[sensors];
            for (int k = 0; k < sensors; k++)
                _share[k] = 1f;
            _run = new int[sensors];
            _lastTicks = new long[sensors];
            _step = new long[sensors];
            _binWeight = new float[sensors * Bins];
            _binNoise = new float[sensors * Bins];
            _weight = new float[sensors];
            _noise = new float[sensors];
        }

        public void Reset()
        {
            Array.Clear(_run, 0, _run.Length);
            Array.Clear(_observed, 0, _observed.Length);
            Array.Clear(_binWeight, 0, _binWeight.Length);
            Array.Clear(_binNoise, 0, _binNoise.Length);
            Array.Clear(_weight, 0, _weight.Length);
            Array.Clear(_noise, 0, _noise.Length);
            Array.Clear(_shareWeight, 0, _shareWeight.Length);
            for (int k = 0; k < _sensors; k++)
                _share[k] = 1f;
        }

        /// <summary>How much of the distance rule the sensor's noise follows across the body, in [0, 1]: a joint's weight
        /// is (1 − share) × the body's middle distance weight + share × its own (1: σ² ∝ d⁴ as
        /// <see cref="FusionSettings.DistanceExponent"/> says; 0: one noise for the whole body whatever the joint's
        /// depth). Measured from the joints nearer and farther than the middle, as the exponent of their noise ratio
        /// against their distance weights' ratio; 1 until measured (<see cref="ShareFrames"/>).</summary>
        public float DistanceShare(int sensor) => _share[sensor];

        /// <summary>The body's middle distance weight: the mean of its limb joints' (joint j's at <c>scales[map[j]]</c>;
        /// one not positive counts as 1), as <see cref="EndFrame"/> takes it.</summary>
        public static float Middle(float[] scales, int[] map)
        {
            float sum = 0f;
            for (int q = 0; q < s_joints.Length; q++)
            {
                float c = scales[map[s_joints[q]]];
                sum += c > 0f ? c : 1f;
            }
            return sum / s_joints.Length;
        }

        /// <summary>Whether any view of the sensor has been measured long enough to be used.</summary>
        public bool IsWarm(int sensor)
        {
            for (int b = 0; b < Bins; b++)
                if (_binWeight[sensor * Bins + b] >= WarmFrames)
                    return true;
            return false;
        }

        /// <summary>1 / the noise estimate over all views (m⁻²): the sensor's inverse-variance weight, up to a factor all share.</summary>
        public float Precision(int sensor) => 1f / MathF.Max(_noise[sensor], MinimumNoise);

        /// <summary>1 / the noise estimate at view cosine <paramref name="view"/> (1: the person faces the sensor, −1: their
        /// back), between the two nearest bins when both are measured; false (and 0) when the nearest bin is not yet
        /// measured: noise can change a lot between views, so another view's figure is no estimate of this one's.</summary>
        public bool TryPrecision(int sensor, float view, out float precision)
        {
            float p = Position(view);
            int nearest = (int)MathF.Round(p);
            int at = sensor * Bins;
            precision = 0f;
            if (_binWeight[at + nearest] < WarmFrames)
                return false;
            int other = p >= nearest ? Math.Min(nearest + 1, Bins - 1) : nearest - 1;
            float t = MathF.Abs(p - nearest);
            float noise = _binWeight[at + other] >= WarmFrames
                ? _binNoise[at + nearest] * (1f - t) + _binNoise[at + other] * t
                : _binNoise[at + nearest];
            precision = 1f / MathF.Max(noise, MinimumNoise);
            return true;
        }

        /// <summary>The sensor did not see the person this frame.</summary>
        public void Miss(int sensor) => _run[sensor] = 0;

        /// <summary><see cref="Observe(int, long, Vector3[], JointTrackingState[], int[], float, float[])"/> from the front, unscaled.</summary>
        public void Observe(int sensor, long ticks, Vector3[] positions, JointTrackingState[] states, int[] map) =>
            Observe(sensor, ticks, positions, states, map, 1f, null);

        /// <summary>The joints of <paramref name="sensor"/>'s frame stamped <paramref name="ticks"/> (its own clock):
        /// joint j is <c>positions[map[j]]</c> (reference space) with state <c>states[map[j]]</c> (the map undoes a
        /// back view's label swap), seen at view cosine <paramref name="view"/>; joint j's share of the noise sample
        /// is taken times <c>scales[map[j]]</c> (null: 1), its distance weight, so noise that grows with distance is
        /// measured as at the reference distance (multiply a precision by the same factor). Call for each sensor
        /// that sees the person, then <see cref="EndFrame"/>; a frame already observed (the same ticks again) is skipped.</summary>
        public void Observe(int sensor, long ticks, Vector3[] positions, JointTrackingState[] states, int[] map, float view, float[]? scales)
        {
            if (_run[sensor] > 0)
            {
                long step = ticks - _lastTicks[sensor];
                if (step == 0)
                    return;
                if (step < 0 || (_run[sensor] >= 2 && step * 2 > _step[sensor] * 3))
                    _run[sensor] = 0;
                _step[sensor] = step;
            }
            _lastTicks[sensor] = ticks;
            var last = _last[sensor];
            var beforeLast = _beforeLast[sensor];
            var d = _d[sensor];
            bool differences = _run[sensor] >= 2;
            int n = 0;
            for (int q = 0; q < s_joints.Length; q++)
            {
                int at = map[s_joints[q]];
                var x = states[at] == JointTrackingState.Tracked ? positions[at] : new Vector3(float.NaN);
                float c = scales == null ? 1f : scales[at];
                _scale[sensor][q] = c > 0f ? c : 1f;
                d[q] = differences ? x - 2f * last[q] + beforeLast[q] : new Vector3(float.NaN);
                // NaN (a joint not Tracked in one of the three frames) fails the comparison.
                if (d[q].X * d[q].X >= 0f)
                    n++;
                beforeLast[q] = last[q];
                last[q] = x;
            }
            _run[sensor] = Math.Min(_run[sensor] + 1, 2);
            _observed[sensor] = n >= 4;
            _view[sensor] = float.IsNaN(view) ? 1f : Math.Clamp(view, -1f, 1f);
        }

        /// <summary>Files each observed sensor's noise sample of this frame against the others observed with it.</summary>
        public void EndFrame()
        {
            for (int k = 0; k < _sensors; k++)
            {
                if (!_observed[k])
                    continue;
                var dk = _d[k];
                var scale = _scale[k];
                // Each joint's noise is taken as at its weight (1 − share) × the middle's + share × its own: the
                // measured law, between one figure per body and the full distance rule.
                float pivot = 0f;
                for (int q = 0; q < s_joints.Length; q++)
                    pivot += scale[q];
                pivot /= s_joints.Length;
                float share = _share[k];
                float sum = 0f, nearSum = 0f, farSum = 0f, nearRatio = 0f, farRatio = 0f;
                int n = 0, near = 0, far = 0;
                for (int o = 0; o < _sensors; o++)
                {
                    if (o == k || !_observed[o])
                        continue;
                    var other = _d[o];
                    for (int q = 0; q < s_joints.Length; q++)
                    {
                        float own = dk[q].X * dk[q].X + dk[q].Y * dk[q].Y + dk[q].Z * dk[q].Z;
                        float shared = dk[q].X * other[q].X + dk[q].Y * other[q].Y + dk[q].Z * other[q].Z;
                        // NaN on either side (not Tracked) fails both comparisons and is skipped.
                        if (!(own >= 0f) || !(shared * shared >= 0f))
                            continue;
                        float raw = MathF.Min(own, ClampSquared) - Math.Clamp(shared, -ClampSquared, ClampSquared);
                        float ratio = scale[q] / pivot;
                        sum += raw * ((1f - share) * pivot + share * scale[q]);
                        n++;
                        if (ratio > 1.02f)
                        {
                            nearSum += raw * pivot;
                            nearRatio += ratio;
                            near++;
                        }
                        else if (ratio < 0.98f)
                        {
                            farSum += raw * pivot;
                            farRatio += ratio;
                            far++;
                        }
                    }
                }
                if (n >= 4)
                    File(k, sum / n);
                if (near > 0 && far > 0)
                    UpdateShare(k, nearSum / near, farSum / far, nearRatio / near, farRatio / far);
            }
            Array.Clear(_observed, 0, _observed.Length);
        }

        /// <summary>Under noise ∝ weight^−share, noise near / noise far = (weight near / weight far)^−share.</summary>
        private void UpdateShare(int k, float nearNoise, float farNoise, float nearRatio, float farRatio)
        {
            float w = _shareWeight[k] = _shareWeight[k] * (1f - 1f / Memory) + 1f;
            _nearNoise[k] += (nearNoise - _nearNoise[k]) / w;
            _farNoise[k] += (farNoise - _farNoise[k]) / w;
            _nearRatio[k] += (nearRatio - _nearRatio[k]) / w;
            _farRatio[k] += (farRatio - _farRatio[k]) / w;
            if (_shareWeight[k] < ShareFrames || !(_nearNoise[k] > 0f) || !(_farNoise[k] > 0f))
                return;
            float spread = MathF.Log(_nearRatio[k] / _farRatio[k]);
            if (!(spread > 0.05f))
                return;
            float share = -MathF.Log(_nearNoise[k] / _farNoise[k]) / spread;
            _share[k] = share >= 0f ? MathF.Min(share, 1f) : 0f;
        }

        private void File(int sensor, float sample)
        {
            float p = Position(_view[sensor]);
            int b0 = Math.Min((int)p, Bins - 2);
            float t = p - b0;
            int at = sensor * Bins + b0;
            Update(ref _binWeight[at], ref _binNoise[at], 1f - t, sample);
            Update(ref _binWeight[at + 1], ref _binNoise[at + 1], t, sample);
            Update(ref _weight[sensor], ref _noise[sensor], 1f, sample);
        }

        /// <summary>An exponentially weighted mean over about <see cref="Memory"/> samples of weight 1; until then the plain mean.</summary>
        private static void Update(ref float weight, ref float mean, float w, float sample)
        {
            if (!(w > 0f))
                return;
            weight = weight * (1f - w / Memory) + w;
            mean += (sample - mean) * (w / weight);
        }

        /// <summary>The view cosine on the bin axis: −1 → 0, 1 → Bins − 1.</summary>
        private static float Position(float view) => (Math.Clamp(view, -1f, 1f) + 1f) * 0.5f * (Bins - 1);
    }
}
