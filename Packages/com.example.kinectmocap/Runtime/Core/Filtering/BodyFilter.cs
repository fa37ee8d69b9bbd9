// Smooths one person's joints in place (One Euro, or the Kinect SDK's Holt filter), aware of tracking states and ids.
using System;
using System.Numerics;

namespace KinectMocap
{
    /// <summary>One instance per tracked person; not thread-safe. <see cref="Step"/> allocates nothing.
    /// With <see cref="BodyFilterMethod.Holt"/> positions go through <see cref="HoltJointFilter"/> instead
    /// (Inferred joints with doubled radii) and the rest of this paragraph is about One Euro.
    /// Tracked joints use their group's parameters, Inferred joints the same scaled by
    /// <see cref="BodyFilterSettings.InferredCutoffScale"/>. NotTracked joints (and joints whose
    /// position is not finite) do not touch the filter: they get the last filtered value and are
    /// left NotTracked (before any filtered value exists they keep their input, zero if it is not
    /// finite); the time they were missing is added to their next step so the speed
    /// estimate stays right. A body with a different tracking id restarts every filter.</summary>
    public sealed class BodyFilter
    {
        private readonly JointSet _jointSet;
        private readonly OneEuroVectorFilter[] _positions = new OneEuroVectorFilter[Body.MaxJoints];
        private readonly OneEuroRotationFilter[] _orientations = new OneEuroRotationFilter[Body.MaxJoints];
        private readonly HoltJointFilter[] _holt = new HoltJointFilter[Body.MaxJoints];
        private readonly AlphaBetaJointFilter[] _alphaBeta = new AlphaBetaJointFilter[Body.MaxJoints];
        private readonly float[] _positionGap = new float[Body.MaxJoints];
        private readonly float[] _orientationGap = new float[Body.MaxJoints];
        private readonly OneEuroParameters[] _tracked = new OneEuroParameters[Body.MaxJoints];
        private readonly OneEuroParameters[] _inferred = new OneEuroParameters[Body.MaxJoints];
        private OneEuroParameters _orientationTracked;
        private OneEuroParameters _orientationInferred;
        private BodyFilterMethod _method;
        private HoltParameters _holtTracked;
        private HoltParameters _holtInferred;
        private AlphaBetaParameters _alphaBetaTracked;
        private AlphaBetaParameters _alphaBetaInferred;
        // Per-frame scratch for the joints on the common path (filter started, usable sample, valid
        // dt): their cutoffs' square roots and α divisions run as vectors, several joints at a time.
        private readonly Vector3[] _derivative = new Vector3[Body.MaxJoints];
        private readonly float[] _speedSquared = new float[Body.MaxJoints];
        private readonly float[] _minCutoff = new float[Body.MaxJoints];
        private readonly float[] _beta = new float[Body.MaxJoints];
        private readonly float[] _step = new float[Body.MaxJoints];
        private readonly float[] _alpha = new float[Body.MaxJoints];
        // The pelvis and chest fit after the per-joint filter (Kinect v2 only; null for other joint sets).
        private readonly TorsoRigidFit? _torso;
        private bool _rigidTorso;
        private ulong _trackingId;
        private bool _hasBody;

        /// <summary>Seconds without a usable sample after which an alpha-beta joint restarts (0.2 s, six frames).</summary>
        private const float MaxAlphaBetaGap = 0.2f;

        public BodyFilter(JointSet jointSet, BodyFilterSettings settings)
        {
            _jointSet = jointSet ?? throw new ArgumentNullException(nameof(jointSet));
            if (jointSet == JointSets.KinectV2)
                _torso = new TorsoRigidFit();
            Configure(settings);
        }

        public JointSet JointSet => _jointSet;

        /// <summary>The tracking id the state belongs to; meaningful once <see cref="HasState"/>.</summary>
        public ulong TrackingId => _trackingId;

        public bool HasState => _hasBody;

        /// <summary>Takes new parameters without losing the filter state (for live tuning).</summary>
        public void Configure(BodyFilterSettings settings)
        {
            if (settings == null)
                throw new ArgumentNullException(nameof(settings));
            float scale = settings.InferredCutoffScale;
            for (int j = 0; j < _jointSet.Count; j++)
            {
                var p = settings[JointGroups.Of(_jointSet, j)];
                _tracked[j] = p;
                _inferred[j] = p.Scaled(scale);
            }
            _orientationTracked = settings.Orientation;
            _orientationInferred = settings.Orientation.Scaled(scale);
            if (settings.Method != _method)
            {
                // The other method's state is stale: positions restart at their next sample.
                Array.Clear(_positions, 0, _positions.Length);
                Array.Clear(_holt, 0, _holt.Length);
                Array.Clear(_alphaBeta, 0, _alphaBeta.Length);
                Array.Clear(_positionGap, 0, _positionGap.Length);
            }
            _method = settings.Method;
            _holtTracked = settings.Holt;
            _holtInferred = settings.Holt.ForInferred();
            _alphaBetaTracked = settings.AlphaBeta;
            _alphaBetaInferred = settings.AlphaBeta.Scaled(scale);
            if (settings.RigidTorso != _rigidTorso)
                _torso?.Reset();
            _rigidTorso = settings.RigidTorso;
        }

        public void Reset()
        {
            Array.Clear(_positions, 0, _positions.Length);
            Array.Clear(_orientations, 0, _orientations.Length);
            Array.Clear(_holt, 0, _holt.Length);
            Array.Clear(_alphaBeta, 0, _alphaBeta.Length);
            Array.Clear(_positionGap, 0, _positionGap.Length);
            Array.Clear(_orientationGap, 0, _orientationGap.Length);
            _torso?.Reset();
            _hasBody = false;
            _trackingId = 0;
        }

        /// <summary>Filters <paramref name="body"/> in place; <paramref name="dt"/> is the time in
        /// seconds since the previous call (from frame timestamps, not a clock). A dt that is not
        /// positive and finite holds every joint at its last filtered value. With
        /// <see cref="BodyFilterSettings.RigidTorso"/> the pelvis and chest are then fitted rigidly.</summary>
        public void Step(Body body, float dt)
        {
            if (body == null)
                throw new ArgumentNullException(nameof(body));
            StepPositions(body, dt);
            if (_rigidTorso && _torso != null)
                _torso.Step(body, dt);
        }

        private void StepPositions(Body body, float dt)
        {
            if (!_hasBody || body.TrackingId != _trackingId)
            {
                Reset();
                _trackingId = body.TrackingId;
                _hasBody = true;
            }
            bool dtValid = dt > 0f && !float.IsInfinity(dt);
            if (_method != BodyFilterMethod.OneEuro)
            {
                StepJointByJoint(body, dtValid, dt);
                return;
            }
            var positions = body.Positions;
            var states = body.States;
            float cachedStep = float.NaN, cachedCutoff = float.NaN, cachedInverse = 0f, cachedAlpha = 0f;
            // Bit j: joint j waits for the vector pass (Body.MaxJoints is 32).
            uint pending = 0;
            int count = _jointSet.Count;
            for (int j = 0; j < count; j++)
            {
                var state = states[j];
                bool usable = state != JointTrackingState.NotTracked && Rotations.IsFinite(positions[j]);
                if (!usable)
                {
                    if (_positions[j].IsInitialized)
                        positions[j] = _positions[j].Value;
                    else if (!Rotations.IsFinite(positions[j]))
                        positions[j] = Vector3.Zero;
                    if (state != JointTrackingState.NotTracked)
                    {
                        states[j] = JointTrackingState.NotTracked;
                        body.Confidences[j] = 0f;
                    }
                    if (dtValid && _positions[j].IsInitialized)
                        _positionGap[j] += dt;
                }
                else if (dtValid && _positions[j].IsInitialized)
                {
                    float step = dt + _positionGap[j];
                    _positionGap[j] = 0f;
                    ref readonly var p = ref state == JointTrackingState.Tracked ? ref _tracked[j] : ref _inferred[j];
                    // 1/dt and the derivative's α are the same for every joint of a frame that has no
                    // gap behind it and shares the derivative cutoff: recomputed only when the step or the
                    // cutoff differs from the previous joint's (a gap, or a switch between Tracked and Inferred).
                    if (step != cachedStep || p.DerivativeCutoff != cachedCutoff)
                    {
                        cachedStep = step;
                        cachedCutoff = p.DerivativeCutoff;
                        cachedInverse = 1f / step;
                        cachedAlpha = OneEuroFilter.Alpha(p.DerivativeCutoff, step);
                    }
                    // The cutoff's square root and the α's division wait for the vector pass below.
                    var derivative = _positions[j].SmoothedDerivative(positions[j], cachedInverse, cachedAlpha);
                    _derivative[j] = derivative;
                    _speedSquared[j] = Rotations.Dot(derivative, derivative);
                    _minCutoff[j] = p.MinCutoff;
                    _beta[j] = p.Beta;
                    _step[j] = step;
                    pending |= 1u << j;
                }
                else
                {
                    float step = dtValid ? dt + _positionGap[j] : dt;
                    if (dtValid)
                        _positionGap[j] = 0f;
                    positions[j] = _positions[j].Step(positions[j], step, state == JointTrackingState.Tracked ? _tracked[j] : _inferred[j]);
                }

                if (body.HasOrientations)
                    StepOrientation(body, j, dtValid, dt);
            }
            if (pending == 0)
                return;
            PendingAlphas(count);
            for (int j = 0; j < count; j++)
                if ((pending & (1u << j)) != 0)
                    positions[j] = _positions[j].Commit(positions[j], _derivative[j], _alpha[j]);
        }

        /// <summary>The Holt and alpha-beta paths, one joint at a time. Unusable joints are handled as in
        /// the One Euro path; a dt that is not positive and finite holds every started joint.</summary>
        private void StepJointByJoint(Body body, bool dtValid, float dt)
        {
            var positions = body.Positions;
            var states = body.States;
            bool holt = _method == BodyFilterMethod.Holt;
            for (int j = 0; j < _jointSet.Count; j++)
            {
                var state = states[j];
                bool started = holt ? _holt[j].IsInitialized : _alphaBeta[j].IsInitialized;
                var held = holt ? _holt[j].Value : _alphaBeta[j].Value;
                bool usable = state != JointTrackingState.NotTracked && Rotations.IsFinite(positions[j]);
                if (!usable)
                {
                    if (started)
                        positions[j] = held;
                    else if (!Rotations.IsFinite(positions[j]))
                        positions[j] = Vector3.Zero;
                    if (state != JointTrackingState.NotTracked)
                    {
                        states[j] = JointTrackingState.NotTracked;
                        body.Confidences[j] = 0f;
                    }
                    if (dtValid && started)
                        _positionGap[j] += dt;
                }
                else if (started && !dtValid)
                    positions[j] = held;
                else if (holt)
                    // Frame-based, as in the SDK: a gap counts as one frame.
                    positions[j] = _holt[j].Step(positions[j], state == JointTrackingState.Tracked ? _holtTracked : _holtInferred);
                else
                {
                    float step = dt + _positionGap[j];
                    _positionGap[j] = 0f;
                    // After a long gap the velocity is stale: restart the joint at its sample.
                    if (step > MaxAlphaBetaGap)
                        _alphaBeta[j].Reset();
                    positions[j] = _alphaBeta[j].Step(positions[j], step, state == JointTrackingState.Tracked ? _alphaBetaTracked : _alphaBetaInferred);
                }
                if (body.HasOrientations)
                    StepOrientation(body, j, dtValid, dt);
            }
        }

        private void StepOrientation(Body body, int j, bool dtValid, float dt)
        {
            var orientations = body.Orientations;
            var state = body.States[j];
            var q = orientations[j];
            if (!Rotations.IsFinite(q) || !(q.LengthSquared() > Rotations.MinLengthSquared))
            {
                // An invalid orientation (Kinect v2 leaves leaf joints zero) stays invalid.
                orientations[j] = default;
                return;
            }
            if (state == JointTrackingState.NotTracked)
            {
                if (_orientations[j].IsInitialized)
                {
                    orientations[j] = _orientations[j].Value;
                    if (dtValid)
                        _orientationGap[j] += dt;
                }
                return;
            }
            float rotationStep = dtValid ? dt + _orientationGap[j] : dt;
            if (dtValid)
                _orientationGap[j] = 0f;
            orientations[j] = _orientations[j].Step(q, rotationStep, state == JointTrackingState.Tracked ? _orientationTracked : _orientationInferred);
        }

        /// <summary>OneEuroFilter.Alpha(min + β·sqrt(speed²), step) for joints 0..count-1, the same
        /// operations in the same order as the scalar path (so the same bits), Vector&lt;float&gt;.Count
        /// joints at a time; entries of joints not pending are computed from stale inputs and ignored.</summary>
        private void PendingAlphas(int count)
        {
            int width = Vector<float>.Count;
            int k = 0;
            if (Vector.IsHardwareAccelerated)
            {
                var twoPi = new Vector<float>(2f * MathF.PI);
                var one = Vector<float>.One;
                var infinity = new Vector<float>(float.PositiveInfinity);
                for (; k < count && k + width <= Body.MaxJoints; k += width)
                {
                    var cutoff = new Vector<float>(_minCutoff, k) + new Vector<float>(_beta, k) * Vector.SquareRoot(new Vector<float>(_speedSquared, k));
                    var r = twoPi * cutoff * new Vector<float>(_step, k);
                    Vector.ConditionalSelect(Vector.Equals(r, infinity), one, r / (one + r)).CopyTo(_alpha, k);
                }
            }
            for (; k < count; k++)
                _alpha[k] = OneEuroFilter.Alpha(_minCutoff[k] + _beta[k] * MathF.Sqrt(_speedSquared[k]), _step[k]);
        }
    }
}
