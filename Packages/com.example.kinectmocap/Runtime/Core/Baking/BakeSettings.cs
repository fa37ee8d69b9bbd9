// Everything a bake depends on besides the take, the avatar and the edits; re-run a bake with
// other settings at any time, the take is unchanged.
using System;

namespace KinectMocap
{
    [Serializable]
    public sealed class BakeSettings
    {
        public RetargetOptions Retarget = new RetargetOptions();

        /// <summary>Joint smoothing before solving.</summary>
        public BodyFilterPreset Filter = BodyFilterPreset.Default;

        /// <summary>Filter forwards and backwards over the whole take (no lag); off filters forwards
        /// only, as the live path does.</summary>
        public bool ZeroLag = true;

        /// <summary>With a filter, also smooth each bone's solved rotation forwards and backwards
        /// (zero lag), more for short, noisy segments such as hands and feet: the sensor's joints are
        /// a few centimetres apart there, so their noise is tens of degrees of rotation noise.</summary>
        public bool SmoothRotations = true;

        public bool CorrectTurnAround = true;

        /// <summary>A shallow copy (the retarget options and the rest are shared, not copied).</summary>
        internal BakeSettings Copy() => (BakeSettings)MemberwiseClone();

        /// <summary>Put frames the sensor dropped back on the nominal grid before solving, so the
        /// clip has one key slot per nominal frame.</summary>
        public bool ResampleDroppedFrames = true;

        public BodySelection Selection = BodySelection.Closest;

        public ulong TrackingId;

        /// <summary>Keyframe reduction bound for rotations, degrees (Unity's importer default is 0.5).</summary>
        public float RotationErrorDegrees = 0.5f;

        /// <summary>Keyframe reduction bound for positions, metres.</summary>
        public float PositionErrorMetres = 0.0005f;

        /// <summary>Turn keyframe reduction off: a key on every frame.</summary>
        public bool KeepEveryFrame;

        /// <summary>After filtering, hold each planted foot where it was put down (contact lock): the
        /// body is moved horizontally, and with both feet down the legs bent by a two-bone solve, so the
        /// foot does not slide while in contact. Frames with no foot in contact are not changed. Needs
        /// <see cref="RetargetOptions.Grounding"/>. Off by default: it moves the body by centimetres
        /// (up to 15 cm) from where the performer was, and on noisy takes of real walking it still
        /// leaves slides over 1 cm (see Documentation~/retargeting.md, "Feet and floor").</summary>
        public bool FootLock;

        /// <summary>Contact detection: a foot touches the floor while its height above its rest height
        /// is below this (metres) and it moves slower than <see cref="FootContactSpeed"/>; it lifts off
        /// above twice either (hysteresis).</summary>
        public float FootContactHeightMetres = 0.03f;

        /// <summary>Horizontal speed of the ankle (m/s) below which a low foot counts as planted.</summary>
        public float FootContactSpeed = 0.3f;

        /// <summary>Frames at each end of a contact over which the lock blends in and out.</summary>
        public int FootLockBlendFrames = 3;

        /// <summary>How far (metres) a planted foot's solved ankle may be from the spot the lock holds it on
        /// before the spot follows it: noise inside it is held still, motion beyond it (a foot pivoting
        /// through a turn, the sensor's slow drift, the ankle rolling as the heel lifts) is followed rather
        /// than fought by bending the legs. 4 cm by default; 0.15 (the lock's largest correction) holds
        /// nearly every contact on one spot, as the lock did before, stiller on walking but at a higher
        /// limb direction cost
        /// (Documentation~/retargeting.md, "Feet and floor").</summary>
        public float FootLockSlackMetres = 0.04f;
    }
}
