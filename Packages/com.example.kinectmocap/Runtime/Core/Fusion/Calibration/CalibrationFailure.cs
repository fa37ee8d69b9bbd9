// Why a body calibration was refused: each value is a different thing for the user to do.
namespace KinectMocap
{
    public enum CalibrationFailure
    {
        /// <summary>The calibration succeeded.</summary>
        None = 0,
        /// <summary>The recordings are not both Kinect v2 (the left/right swap is defined for its 25 joints).</summary>
        UnsupportedJointSet = 1,
        /// <summary>Too few frames of B have an A frame within half a frame with enough joints Tracked in both
        /// (no overlap in time, a wrong clock offset, or the performer out of one sensor's view).</summary>
        TooFewPairedFrames = 2,
        /// <summary>The joints that fit span too thin a volume over the take (the performer stood still, or
        /// only moved in a plane): the transform is not determined well enough.</summary>
        TooLittleMotion = 3,
        /// <summary>No rigid transform, under either left/right labelling, fits enough of the joints (the
        /// sensors see different people or times, or one sensor's skeleton is mangled).</summary>
        NoConsistentFit = 4,
        /// <summary>Two clearly different transforms fit about equally well (the front/back ambiguity of a
        /// body seen only from behind, or a near-symmetric pose held throughout).</summary>
        AmbiguousFit = 5,
        /// <summary>Parts of the take want clearly different transforms (a block of about 2 s refits more than
        /// <see cref="CalibrationSettings.MaxBlockDegrees"/> or <see cref="CalibrationSettings.MaxBlockMetres"/>
        /// away): usually a wrong clock offset, which during a turn looks like a rotation about the performer.</summary>
        InconsistentFit = 6,
    }
}
