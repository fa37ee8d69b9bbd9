// Offline smoothing of joints that move nearly as one body (the pelvis, the shoulder girdle): the
// group's rigid motion and each joint's offset from it are smoothed as separate series.
using System;
using System.Numerics;

namespace KinectMocap
{
    /// <summary>Per frame, the group's mean shape (a template, from the per-joint smoothed track) is
    /// fitted rigidly to the raw joints (<see cref="RigidAlignment"/>, weighted by 1 / noise factor²);
    /// each joint is then the sum of two series smoothed on their own by <see cref="AdaptiveSeriesSmoother"/>:
    /// its point on the fitted body, which carries the motion but only 6 of the group's 3N degrees of
    /// freedom of noise (for four joints, half the noise variance), and its residual from the body, which
    /// carries the rest of the noise and only the group's slow change of shape (breathing, shrugs), so its
    /// smoother measures a small jerk and cuts low. With no change of shape this is a rigid-body smoother;
    /// with a change of shape the residual's smoother follows it. Positions in metres. Scratch: 12 bytes a
    /// frame and joint of the group plus 13 a frame, reused; not thread-safe.</summary>
    internal sealed class RigidGroupSmoother
    {
        private const int JointCount = 25;

        /// <summary>A fit needs this many joints measured in the frame; with fewer the frame keeps the
        /// per-joint result for the body part (the residual is then unmeasured).</summary>
        private const int MinJoints = 3;

        /// <summary>Template refinements (fit the mean shape to every frame, average the frames back into the
        /// template's space); the second changes it by well under a millimetre.</summary>
        private const int TemplatePasses = 2;

        private Vector3[] _template = Array.Empty<Vector3>(), _target = Array.Empty<Vector3>(), _sum = Array.Empty<Vector3>();
        private float[] _weights = Array.Empty<float>();
        private Vector3[] _body = Array.Empty<Vector3>(), _smoothed = Array.Empty<Vector3>();
        private bool[] _fitted = Array.Empty<bool>();

        /// <summary>Smooths the <paramref name="group"/>'s joints of <paramref name="track"/> in place.
        /// <paramref name="raw"/>, <paramref name="factor"/> and <paramref name="good"/> are per element and
        /// joint (i * 25 + j): the measurements before smoothing, their noise factors, and whether each is a
        /// measurement the per-joint pass kept (not missing, not bridged as a glitch); the track holds that
        /// pass's result, which the template is taken from and which frames with fewer than three joints kept
        /// keep.</summary>
        public void Apply(OfflineTrack track, KinectV2Joint[] group, Vector3[] raw, double[] factor, bool[] good,
            AdaptiveSeriesSmoother series, OfflineSmootherSettings s)
        {
            int n = track.Count;
            int g = group.Length;
            Ensure(n, g);
            var pos = track.Positions;
            if (!Template(track, group, good))
                return;

            // The body's pose per frame, fitted to the raw joints the per-joint pass kept (a joint missing or
            // bridged there has no say: a long gap's estimate is an extrapolation).
            int fittedFrames = 0;
            for (int i = 0; i < n; i++)
            {
                int kept = 0;
                for (int k = 0; k < g; k++)
                {
                    int a = i * JointCount + (int)group[k];
                    bool ok = good[a];
                    _target[k] = ok ? raw[a] : Vector3.Zero;
                    _weights[k] = ok ? (float)(1.0 / (factor[a] * factor[a])) : 0f;
                    if (ok)
                        kept++;
                }
                _fitted[i] = kept >= MinJoints;
                if (!_fitted[i])
                    continue;
                var fit = RigidAlignment.Solve(new ReadOnlySpan<Vector3>(_template, 0, g), new ReadOnlySpan<Vector3>(_target, 0, g),
                    new ReadOnlySpan<float>(_weights, 0, g));
                fittedFrames++;
                for (int k = 0; k < g; k++)
                    _body[i * g + k] = fit.Apply(_template[k]);
            }
            if (fittedFrames < 2)
                return;

            for (int k = 0; k < g; k++)
            {
                int j = (int)group[k];
                // The joint's point on the body.
                for (int i = 0; i < n; i++)
                {
                    int row = track.At(i, 0);
                    series.Z[i] = _body[i * g + k];
                    series.Use[i] = _fitted[i];
                    series.Tracked[i] = track.States[row + j] == JointTrackingState.Tracked;
                    series.Factor[i] = factor[i * JointCount + j];
                }
                if (!series.Smooth(s, s.MinSigma, s.NoiseScale, double.MaxValue))
                    continue;
                Array.Copy(series.Z, _smoothed, n);

                // Its offset from the body.
                for (int i = 0; i < n; i++)
                {
                    int a = i * JointCount + j;
                    series.Use[i] = _fitted[i] && good[a];
                    series.Z[i] = series.Use[i] ? raw[a] - _body[i * g + k] : Vector3.Zero;
                }
                if (!series.Smooth(s, s.MinSigma, s.NoiseScale, double.MaxValue, Math.Min(s.MinCutoff, s.RigidResidualCutoff)))
                    continue;
                for (int i = 0; i < n; i++)
                    if (_fitted[i])
                        pos[track.At(i, j)] = _smoothed[i] + series.Z[i];
            }
        }

        /// <summary>The group's mean shape about its centroid, from the per-joint smoothed track over the frames
        /// where every joint was kept: the first such frame, then refined. False when no frame has them all.</summary>
        private bool Template(OfflineTrack track, KinectV2Joint[] group, bool[] good)
        {
            int n = track.Count;
            int g = group.Length;
            var pos = track.Positions;
            int first = -1;
            for (int i = 0; i < n && first < 0; i++)
                if (AllKept(track, group, good, i))
                    first = i;
            if (first < 0)
                return false;
            for (int k = 0; k < g; k++)
                _template[k] = pos[track.At(first, (int)group[k])];
            Centre(_template, g);
            var sum = _sum;
            for (int pass = 0; pass < TemplatePasses; pass++)
            {
                Array.Clear(sum, 0, g);
                int frames = 0;
                for (int i = 0; i < n; i++)
                {
                    if (!AllKept(track, group, good, i))
                        continue;
                    for (int k = 0; k < g; k++)
                        _target[k] = pos[track.At(i, (int)group[k])];
                    var fit = RigidAlignment.Solve(new ReadOnlySpan<Vector3>(_template, 0, g), new ReadOnlySpan<Vector3>(_target, 0, g));
                    var back = Quaternion.Conjugate(fit.Rotation);
                    for (int k = 0; k < g; k++)
                        sum[k] += Vector3.Transform(_target[k] - fit.Translation, back);
                    frames++;
                }
                for (int k = 0; k < g; k++)
                    _template[k] = sum[k] / frames;
                Centre(_template, g);
            }
            return true;
        }

        private static void Centre(Vector3[] points, int count)
        {
            var c = Vector3.Zero;
            for (int k = 0; k < count; k++)
                c += points[k];
            c /= count;
            for (int k = 0; k < count; k++)
                points[k] -= c;
        }

        /// <summary>Whether every joint of the group was kept in frame <paramref name="i"/> and has a finite estimate.</summary>
        private static bool AllKept(OfflineTrack track, KinectV2Joint[] group, bool[] good, int i)
        {
            foreach (var joint in group)
                if (!good[i * JointCount + (int)joint] || !Rotations.IsFinite(track.Positions[track.At(i, (int)joint)]))
                    return false;
            return true;
        }

        private void Ensure(int n, int g)
        {
            if (_template.Length < g)
            {
                _template = new Vector3[g];
                _target = new Vector3[g];
                _sum = new Vector3[g];
                _weights = new float[g];
            }
            if (_body.Length < n * g)
                _body = new Vector3[n * g];
            if (_fitted.Length < n)
            {
                _fitted = new bool[n];
                _smoothed = new Vector3[n];
            }
        }
    }
}
