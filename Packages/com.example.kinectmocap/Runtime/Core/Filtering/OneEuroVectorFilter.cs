// One Euro filter state for a 3-D point: one cutoff for all axes, driven by the speed's magnitude.
using System;
using System.Numerics;

namespace KinectMocap
{
    /// <summary>Unlike three scalar filters, the cutoff follows |velocity|, so the smoothing does not
    /// depend on how the motion is oriented against the axes. A mutable struct stepped in place.</summary>
    public struct OneEuroVectorFilter
    {
        private Vector3 _value;
        private Vector3 _derivative;
        private bool _initialized;

        /// <summary>The last output; zero before the first finite sample.</summary>
        public Vector3 Value => _value;

        /// <summary>The smoothed velocity in units per second.</summary>
        public Vector3 Derivative => _derivative;

        public bool IsInitialized => _initialized;

        public void Reset() => this = default;

        /// <summary>Filters one sample taken <paramref name="dt"/> seconds after the previous one.
        /// The first finite sample passes through; a sample with a non-finite component, or a dt
        /// that is not positive and finite, leaves the state alone and returns the held value.</summary>
        public Vector3 Step(Vector3 x, float dt, in OneEuroParameters parameters)
        {
            if (!Rotations.IsFinite(x))
                return _value;
            if (!_initialized)
            {
                _value = x;
                _derivative = Vector3.Zero;
                _initialized = true;
                return x;
            }
            if (!(dt > 0f) || float.IsInfinity(dt))
                return _value;
            return StepInitialized(x, dt, 1f / dt, OneEuroFilter.Alpha(parameters.DerivativeCutoff, dt), parameters);
        }

        /// <summary>Step for an initialized filter, a finite sample and a positive finite dt, with the
        /// per-frame constants 1/dt and the derivative's α (the same for every joint stepped over the
        /// same dt with the same derivative cutoff) computed by the caller.</summary>
        private Vector3 StepInitialized(Vector3 x, float dt, float inverseDt, float derivativeAlpha, in OneEuroParameters parameters)
        {
            var derivative = SmoothedDerivative(x, inverseDt, derivativeAlpha);
            float alpha = OneEuroFilter.Alpha(parameters.MinCutoff + parameters.Beta * MathF.Sqrt(Rotations.Dot(derivative, derivative)), dt);
            return Commit(x, derivative, alpha);
        }

        /// <summary>The first half of a step, state unchanged: the smoothed velocity (units/s) the
        /// sample gives, whose magnitude sets the cutoff of <see cref="Commit"/>'s α.</summary>
        internal Vector3 SmoothedDerivative(Vector3 x, float inverseDt, float derivativeAlpha) =>
            _derivative + derivativeAlpha * ((x - _value) * inverseDt - _derivative);

        /// <summary>The second half of a step: moves the value towards the sample by α and keeps the derivative.</summary>
        internal Vector3 Commit(Vector3 x, Vector3 derivative, float alpha)
        {
            var value = alpha >= 1f ? x : _value + alpha * (x - _value);
            if (!Rotations.IsFinite(value) || !Rotations.IsFinite(derivative))
            {
                // A jump too large to represent: restart at the sample.
                value = x;
                derivative = Vector3.Zero;
            }
            _value = value;
            _derivative = derivative;
            return value;
        }
    }
}
