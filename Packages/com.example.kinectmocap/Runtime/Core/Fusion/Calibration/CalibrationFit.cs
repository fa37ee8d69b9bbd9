// The robust fit behind SensorCalibrator: RANSAC over frames, both left/right labellings of B per frame,
// Horn's method for each hypothesis, then weighted refits on the inliers.
using System;
using System.Collections.Generic;
using System.Numerics;

namespace KinectMocap
{
    /// <summary>Costs are MSAC's: a usable joint pair costs min(d², τ²), a joint usable in A but missing from
    /// B's labelling costs τ², and each frame takes the cheaper of its two labellings. One instance per
    /// calibration; not thread-safe. O(frames × joints) per hypothesis.</summary>
    internal sealed class CalibrationFit
    {
        private const int J = CalibrationPairs.Joints;
        /// <summary>Hypotheses at least this far (radians) from the best count as rivals for the ambiguity check.</summary>
        private const float RivalAngle = 20f * MathF.PI / 180f;

        private readonly CalibrationPairs _pairs;
        private readonly CalibrationSettings _s;
        private readonly float _tau2;
        private readonly Vector3[] _source;
        private readonly Vector3[] _target;
        private readonly float[] _weights;
        private readonly bool[] _swapped;

        public CalibrationFit(CalibrationPairs pairs, CalibrationSettings settings) : this(pairs, settings, settings.InlierThreshold)
        {
        }

        /// <summary>With the inlier distance τ (m) given rather than the settings' (the calibrator widens it to the data's noise).</summary>
        public CalibrationFit(CalibrationPairs pairs, CalibrationSettings settings, float threshold)
        {
            _pairs = pairs;
            _s = settings;
            Threshold = threshold;
            _tau2 = threshold * threshold;
            int capacity = Math.Max(pairs.Count, settings.SampleFrames) * J;
            _source = new Vector3[capacity];
            _target = new Vector3[capacity];
            _weights = new float[capacity];
            _swapped = new bool[pairs.Count];
        }

        /// <summary>The inlier distance τ, metres.</summary>
        public float Threshold { get; }

        /// <summary>Whether B's labels were swapped in each paired frame under the last transform evaluated by <see cref="Statistics"/>.</summary>
        public bool[] Swapped => _swapped;

        /// <summary>RANSAC: the lowest-cost hypothesis and the lowest-cost rival at least 20° away (cost
        /// +∞ when none). False when no sample gave a usable hypothesis.</summary>
        public bool TryRansac(out RigidPose best, out double bestCost, out double rivalCost)
        {
            var rng = new Random(_s.Seed);
            var hypotheses = new List<(RigidPose Pose, double Cost)>();
            int frames = _pairs.Count;
            int sample = Math.Min(_s.SampleFrames, frames);
            Span<int> picked = stackalloc int[4];
            for (int it = 0; it < _s.Iterations; it++)
            {
                for (int i = 0; i < sample; i++)
                {
                    int f;
                    do
                        f = rng.Next(frames);
                    while (Contains(picked.Slice(0, i), f));
                    picked[i] = f;
                }
                for (int combo = 0; combo < 1 << sample; combo++)
                {
                    int n = 0;
                    for (int i = 0; i < sample; i++)
                        n = Gather(picked[i], (combo >> i & 1) != 0, n);
                    if (n < 3)
                        continue;
                    var fit = RigidAlignment.Solve(_source.AsSpan(0, n), _target.AsSpan(0, n));
                    // A wrong labelling combination rarely fits its own sample; skipping it saves scoring it.
                    if (!fit.IsRotationUnique || fit.RootMeanSquareError > Threshold)
                        continue;
                    var pose = new RigidPose(fit.Translation, fit.Rotation);
                    hypotheses.Add((pose, Cost(pose)));
                }
            }
            best = RigidPose.Identity;
            bestCost = double.PositiveInfinity;
            rivalCost = double.PositiveInfinity;
            foreach (var h in hypotheses)
            {
                if (h.Cost < bestCost)
                {
                    bestCost = h.Cost;
                    best = h.Pose;
                }
            }
            foreach (var h in hypotheses)
                if (h.Cost < rivalCost && Rotations.Angle(h.Pose.Rotation, best.Rotation) > RivalAngle)
                    rivalCost = h.Cost;
            return hypotheses.Count > 0;
        }

        /// <summary>Weighted Horn refits on the inliers of the current transform, re-choosing each frame's
        /// labelling every time. Weights follow the sensors' noise model (σ ∝ depth², so w = cA·cB /
        /// (|a|⁴ + |b|⁴)) times the joints' confidences.</summary>
        public RigidPose Refine(RigidPose pose)
        {
            for (int r = 0; r < _s.RefineIterations; r++)
            {
                var m = Matrix4x4.CreateFromQuaternion(pose.Rotation);
                var t = pose.Position;
                int n = 0;
                for (int f = 0; f < _pairs.Count; f++)
                {
                    bool swap = ChooseLabelling(f, m, t);
                    int o = f * J;
                    for (int k = 0; k < J; k++)
                    {
                        float ca = _pairs.ConfidenceA[o + k];
                        int kb = o + (swap ? CalibrationPairs.Opposite(k) : k);
                        float cb = _pairs.ConfidenceB[kb];
                        if (ca == 0f || cb == 0f)
                            continue;
                        var a = _pairs.A[o + k];
                        var b = _pairs.B[kb];
                        if ((Vector3.Transform(b, m) + t - a).LengthSquared() >= _tau2)
                            continue;
                        float la = a.LengthSquared(), lb = b.LengthSquared();
                        _source[n] = b;
                        _target[n] = a;
                        _weights[n] = ca * cb / (la * la + lb * lb + 1e-6f);
                        n++;
                    }
                }
                if (n < 3)
                    break;
                var fit = RigidAlignment.Solve(_source.AsSpan(0, n), _target.AsSpan(0, n), _weights.AsSpan(0, n));
                if (!fit.IsRotationUnique)
                    break;
                pose = new RigidPose(fit.Translation, fit.Rotation);
            }
            return pose;
        }

        /// <summary>Residuals and counts of <paramref name="pose"/>: fills <see cref="Swapped"/>, the result's
        /// residual and inlier fields, and returns the inlier A joints' principal spreads.</summary>
        public void Statistics(RigidPose pose, CalibrationResult result)
        {
            var m = Matrix4x4.CreateFromQuaternion(pose.Rotation);
            var t = pose.Position;
            var residuals = new List<double>();
            int usable = 0, framesUsed = 0, swappedFrames = 0;
            double sx = 0, sy = 0, sz = 0;
            Span<double> c = stackalloc double[9];
            c.Clear();
            for (int f = 0; f < _pairs.Count; f++)
            {
                bool swap = ChooseLabelling(f, m, t);
                _swapped[f] = swap;
                int o = f * J;
                int inliers = 0;
                for (int k = 0; k < J; k++)
                {
                    int kb = o + (swap ? CalibrationPairs.Opposite(k) : k);
                    if (_pairs.ConfidenceA[o + k] == 0f || _pairs.ConfidenceB[kb] == 0f)
                        continue;
                    usable++;
                    var a = _pairs.A[o + k];
                    float d2 = (Vector3.Transform(_pairs.B[kb], m) + t - a).LengthSquared();
                    if (d2 >= _tau2)
                        continue;
                    inliers++;
                    residuals.Add(Math.Sqrt(d2));
                    sx += a.X; sy += a.Y; sz += a.Z;
                    c[0] += (double)a.X * a.X; c[1] += (double)a.X * a.Y; c[2] += (double)a.X * a.Z;
                    c[4] += (double)a.Y * a.Y; c[5] += (double)a.Y * a.Z; c[8] += (double)a.Z * a.Z;
                }
                if (inliers > 0)
                {
                    framesUsed++;
                    if (swap)
                        swappedFrames++;
                }
            }
            int count = residuals.Count;
            result.InlierJoints = count;
            result.FramesUsed = framesUsed;
            result.SwappedFrames = swappedFrames;
            result.InlierShare = usable == 0 ? 0.0 : (double)count / usable;
            if (count == 0)
                return;
            double sum = 0;
            foreach (double r in residuals)
                sum += r * r;
            result.RmsResidual = Math.Sqrt(sum / count);
            residuals.Sort();
            result.MedianResidual = count % 2 == 1 ? residuals[count / 2] : 0.5 * (residuals[count / 2 - 1] + residuals[count / 2]);

            // Covariance about the mean: E[xxᵀ] - μμᵀ.
            double mx = sx / count, my = sy / count, mz = sz / count;
            c[0] = c[0] / count - mx * mx; c[1] = c[1] / count - mx * my; c[2] = c[2] / count - mx * mz;
            c[4] = c[4] / count - my * my; c[5] = c[5] / count - my * mz; c[8] = c[8] / count - mz * mz;
            c[3] = c[1]; c[6] = c[2]; c[7] = c[5];
            Span<double> values = stackalloc double[3];
            Span<double> vectors = stackalloc double[9];
            SymmetricEigensolver.Solve(c, 3, values, vectors);
            double e0 = Math.Sqrt(Math.Max(0, values[0])), e1 = Math.Sqrt(Math.Max(0, values[1])), e2 = Math.Sqrt(Math.Max(0, values[2]));
            double hi = Math.Max(e0, Math.Max(e1, e2)), lo = Math.Min(e0, Math.Min(e1, e2));
            result.PrincipalSpreads = new Vector3((float)hi, (float)(e0 + e1 + e2 - hi - lo), (float)lo);
        }

        /// <summary>The median distance (m) over every usable joint pair of <paramref name="pose"/>, each frame in its
        /// cheaper labelling, outliers included: the scale of the data's noise (0 when nothing pairs).</summary>
        public double MedianDistance(RigidPose pose)
        {
            var m = Matrix4x4.CreateFromQuaternion(pose.Rotation);
            var t = pose.Position;
            var distances = new List<float>();
            for (int f = 0; f < _pairs.Count; f++)
            {
                bool swap = ChooseLabelling(f, m, t);
                int o = f * J;
                for (int k = 0; k < J; k++)
                {
                    int kb = o + (swap ? CalibrationPairs.Opposite(k) : k);
                    if (_pairs.ConfidenceA[o + k] != 0f && _pairs.ConfidenceB[kb] != 0f)
                        distances.Add((Vector3.Transform(_pairs.B[kb], m) + t - _pairs.A[o + k]).Length());
                }
            }
            if (distances.Count == 0)
                return 0.0;
            distances.Sort();
            return distances[distances.Count / 2];
        }

        /// <summary>The noise's share of the joint-pair distances (m): the median, over joints usable in paired frames
        /// f and f + 2, of |r(f) − r(f + 2)| / √2 with r the residual vector of the joint (each frame in its cheaper
        /// labelling). Sensor noise is white, so this is the median distance itself; what a wrong clock leaves
        /// (the pose at one instant against another's) changes slowly and cancels, so a wrong clock cannot widen
        /// τ until it fits. Two frames apart, not one, because A is interpolated between neighbouring frames.</summary>
        public double NoiseDistance(RigidPose pose)
        {
            var m = Matrix4x4.CreateFromQuaternion(pose.Rotation);
            var t = pose.Position;
            var swaps = new bool[_pairs.Count];
            for (int f = 0; f < _pairs.Count; f++)
                swaps[f] = ChooseLabelling(f, m, t);
            var distances = new List<float>();
            for (int f = 0; f + 2 < _pairs.Count; f++)
            {
                int o = f * J, o2 = (f + 2) * J;
                for (int k = 0; k < J; k++)
                {
                    int kb = o + (swaps[f] ? CalibrationPairs.Opposite(k) : k);
                    int kb2 = o2 + (swaps[f + 2] ? CalibrationPairs.Opposite(k) : k);
                    if (_pairs.ConfidenceA[o + k] == 0f || _pairs.ConfidenceB[kb] == 0f || _pairs.ConfidenceA[o2 + k] == 0f || _pairs.ConfidenceB[kb2] == 0f)
                        continue;
                    var r1 = Vector3.Transform(_pairs.B[kb], m) + t - _pairs.A[o + k];
                    var r2 = Vector3.Transform(_pairs.B[kb2], m) + t - _pairs.A[o2 + k];
                    distances.Add((r1 - r2).Length() * 0.70710678f);
                }
            }
            if (distances.Count == 0)
                return 0.0;
            distances.Sort();
            return distances[distances.Count / 2];
        }

        /// <summary>The MSAC cost of a transform over every paired frame.</summary>
        public double Cost(RigidPose pose)
        {
            var m = Matrix4x4.CreateFromQuaternion(pose.Rotation);
            var t = pose.Position;
            double total = 0;
            for (int f = 0; f < _pairs.Count; f++)
            {
                FrameCosts(f, m, t, out double asIs, out double swapped);
                total += Math.Min(asIs, swapped);
            }
            return total;
        }

        /// <summary>True when B's swapped labelling costs less than its labelling as reported (ties: as reported).</summary>
        private bool ChooseLabelling(int f, Matrix4x4 m, Vector3 t)
        {
            FrameCosts(f, m, t, out double asIs, out double swapped);
            return swapped < asIs;
        }

        private void FrameCosts(int f, Matrix4x4 m, Vector3 t, out double asIs, out double swapped)
        {
            int o = f * J;
            float tau2 = _tau2;
            double c0 = 0, c1 = 0;
            var confA = _pairs.ConfidenceA;
            var confB = _pairs.ConfidenceB;
            var a = _pairs.A;
            var b = _pairs.B;
            for (int k = 0; k < J; k++)
            {
                if (confA[o + k] == 0f)
                    continue;
                var pa = a[o + k];
                c0 += confB[o + k] == 0f ? tau2 : Math.Min((Vector3.Transform(b[o + k], m) + t - pa).LengthSquared(), tau2);
                int ko = o + CalibrationPairs.Opposite(k);
                c1 += confB[ko] == 0f ? tau2 : Math.Min((Vector3.Transform(b[ko], m) + t - pa).LengthSquared(), tau2);
            }
            asIs = c0;
            swapped = c1;
        }

        /// <summary>Appends frame f's usable joint pairs in one labelling to the sample arrays from index n.</summary>
        private int Gather(int f, bool swap, int n)
        {
            int o = f * J;
            for (int k = 0; k < J; k++)
            {
                int kb = o + (swap ? CalibrationPairs.Opposite(k) : k);
                if (_pairs.ConfidenceA[o + k] == 0f || _pairs.ConfidenceB[kb] == 0f)
                    continue;
                _source[n] = _pairs.B[kb];
                _target[n] = _pairs.A[o + k];
                n++;
            }
            return n;
        }

        private static bool Contains(ReadOnlySpan<int> values, int value)
        {
            foreach (int v in values)
                if (v == value)
                    return true;
            return false;
        }
    }
}
