// Live: the pelvis and chest joints put where a rigid shape fitted to them says, so each joint's sensor noise is averaged with its neighbours'.
using System;
using System.Numerics;

namespace KinectMocap
{
    /// <summary>Two groups of Kinect v2 joints that move almost as one body: the pelvis (SpineBase, HipLeft,
    /// HipRight, SpineMid) and the chest (SpineShoulder, ShoulderLeft, ShoulderRight, Neck, SpineMid). Each
    /// frame, per group, the group's shape (its joints in its own frame, metres) is fitted rigidly to the
    /// joints as the per-joint filter left them (<see cref="RigidAlignment"/>, weighted: Tracked 1, Inferred
    /// <see cref="InferredWeight"/>, NotTracked and non-finite joints 0 and not moved), and every weighted
    /// joint is moved to where the fitted shape puts it. A rigid fit of n joints keeps 6 of their 3n
    /// coordinates, so white noise on the hips and shoulders, which the thighs' and upper arms' directions
    /// start from, drops by about a third to a half. The shape is not assumed rigid for ever: it follows
    /// each Tracked joint's position in the fitted frame with a low-pass of time constant
    /// <see cref="ShapeTimeConstant"/>, so a shrug or a slouch is taken up within a second. SpineMid sits in
    /// both groups (the chest sees the pelvis fit's SpineMid). A group with fewer than three weighted joints,
    /// or whose shape has no unique rotation or whose fit is not finite, is left as it is (the latter restart
    /// their shape at the next frame with every joint). One instance per person; not thread-safe;
    /// allocates only in the constructor. Measured in Documentation~/retargeting.md, "Live: what was tried".</summary>
    internal sealed class TorsoRigidFit
    {
        /// <summary>Seconds for the shape to take up a lasting change in the joints' layout (63 %). Measured with
        /// `evaluate --live` (retargeting.md): 0.3–0.5 s best, 2 s loses a third of the gain on the CMU walk,
        /// whose shoulders move against the chest.</summary>
        public const float ShapeTimeConstant = 0.5f;

        /// <summary>An Inferred joint's weight in the fit, against 1 for Tracked: the sensor guessed it.</summary>
        public const float InferredWeight = 0.2f;

        private const int MaxGroup = 5;

        private static readonly int[][] s_groups =
        {
            new[] { (int)KinectV2Joint.SpineBase, (int)KinectV2Joint.HipLeft, (int)KinectV2Joint.HipRight, (int)KinectV2Joint.SpineMid },
            new[] { (int)KinectV2Joint.SpineShoulder, (int)KinectV2Joint.ShoulderLeft, (int)KinectV2Joint.ShoulderRight, (int)KinectV2Joint.Neck, (int)KinectV2Joint.SpineMid },
        };

        private readonly Vector3[][] _shape;
        private readonly bool[] _hasShape;
        private readonly Vector3[] _target = new Vector3[MaxGroup];
        private readonly float[] _weight = new float[MaxGroup];

        public TorsoRigidFit()
        {
            _shape = new Vector3[s_groups.Length][];
            for (int g = 0; g < s_groups.Length; g++)
                _shape[g] = new Vector3[s_groups[g].Length];
            _hasShape = new bool[s_groups.Length];
        }

        /// <summary>Forgets the shapes (a new person): the next complete frame of each group starts its shape.</summary>
        public void Reset() => Array.Clear(_hasShape, 0, _hasShape.Length);

        /// <summary>Fits both groups of a Kinect v2 <paramref name="body"/> in place; <paramref name="dt"/> is the
        /// seconds since the previous frame. A dt that is not positive and finite (BodyFilter then holds its
        /// joints) fits with the shapes as they are and does not update them, so held joints stay where the
        /// last frame put them.</summary>
        public void Step(Body body, float dt)
        {
            float follow = dt > 0f && !float.IsInfinity(dt) ? 1f - MathF.Exp(-dt / ShapeTimeConstant) : 0f;
            for (int g = 0; g < s_groups.Length; g++)
                Fit(body, g, follow);
        }

        private void Fit(Body body, int g, float follow)
        {
            var joints = s_groups[g];
            var shape = _shape[g];
            int n = joints.Length;
            var positions = body.Positions;
            var states = body.States;
            int weighted = 0;
            for (int i = 0; i < n; i++)
            {
                int j = joints[i];
                var state = states[j];
                bool usable = state != JointTrackingState.NotTracked && Rotations.IsFinite(positions[j]);
                _target[i] = usable ? positions[j] : Vector3.Zero;
                _weight[i] = !usable ? 0f : state == JointTrackingState.Tracked ? 1f : InferredWeight;
                if (usable)
                    weighted++;
            }
            if (!_hasShape[g])
            {
                // The first frame with every joint: the shape as measured (the fit is free to place its origin).
                if (weighted < n)
                    return;
                Array.Copy(_target, shape, n);
                _hasShape[g] = true;
                return;
            }
            if (weighted < 3)
                return;
            var fit = RigidAlignment.Solve(new ReadOnlySpan<Vector3>(shape, 0, n), new ReadOnlySpan<Vector3>(_target, 0, n), new ReadOnlySpan<float>(_weight, 0, n));
            bool finite = fit.IsRotationUnique;
            for (int i = 0; i < n && finite; i++)
                finite = Rotations.IsFinite(fit.Apply(shape[i]));
            if (!finite)
            {
                // A degenerate shape (coincident or collinear joints) or coordinates too large for the fit: the
                // joints stay as they are, and a complete frame starts the shape again.
                if (weighted == n)
                    Array.Copy(_target, shape, n);
                return;
            }
            var inverse = Quaternion.Conjugate(fit.Rotation);
            for (int i = 0; i < n; i++)
            {
                if (_weight[i] == 0f)
                    continue;
                int j = joints[i];
                var fitted = fit.Apply(shape[i]);
                // The shape follows the measurement seen from the fitted frame (Tracked joints only).
                if (states[j] == JointTrackingState.Tracked)
                    shape[i] += follow * (Vector3.Transform(_target[i] - fit.Translation, inverse) - shape[i]);
                positions[j] = fitted;
            }
        }
    }
}
