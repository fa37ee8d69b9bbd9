// How far a calibration would move if it had seen only part of the take: the pose refitted on each stretch
// of about two seconds, compared with the pose of the whole take.
using System;

namespace KinectMocap
{
    /// <summary>The residual says how noisy the joints are, not how right the transform is: a clock a few frames
    /// off during a steady turn is absorbed by a rotation about the performer (8° and 35 cm for a sensor at
    /// 120°) at a residual no worse than the truth's. What does change is that the absorbing rotation follows
    /// the turning speed, so stretches of the take that move differently want different transforms. The paired
    /// frames are cut into blocks of <see cref="BlockFrames"/> (at least <see cref="MinBlocks"/>), each block's
    /// pose refitted from the whole take's with the same inlier distance, and the largest rotation (degrees)
    /// and position (m, of B's origin) between a block's pose and the whole take's reported. Noise alone moves a
    /// 2 s block by 0.17–0.74° and 0.7–4.3 cm (simulator, 1.5 cm noise), up to 1.3° and 5.5 cm with noise ×3 from
    /// behind (calibration.md). Offline; allocates.</summary>
    internal static class CalibrationConsistency
    {
        public const int BlockFrames = 60;
        public const int MinBlocks = 3;

        /// <summary>False (and zeros) when there are too few paired frames for <see cref="MinBlocks"/> blocks of
        /// half the usual length.</summary>
        public static bool Measure(CalibrationPairs pairs, CalibrationSettings settings, float threshold, RigidPose pose,
            out double degrees, out double metres, out int blocks)
        {
            degrees = metres = 0.0;
            blocks = Math.Max(MinBlocks, pairs.Count / BlockFrames);
            int length = pairs.Count / blocks;
            if (length < BlockFrames / 2)
            {
                blocks = 0;
                return false;
            }
            for (int k = 0; k < blocks; k++)
            {
                var slice = pairs.Slice(k * length, k == blocks - 1 ? pairs.Count - k * length : length);
                var fit = new CalibrationFit(slice, settings, threshold);
                var part = fit.Refine(pose);
                degrees = Math.Max(degrees, Rotations.Angle(part.Rotation, pose.Rotation) * 180.0 / Math.PI);
                metres = Math.Max(metres, (part.Position - pose.Position).Length());
            }
            return true;
        }
    }
}
