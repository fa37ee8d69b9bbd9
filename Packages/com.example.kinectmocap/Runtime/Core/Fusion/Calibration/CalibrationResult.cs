// What body calibration found: the transform from sensor B's capture space into the reference sensor A's,
// how well it fits, and, when it refused, why.
using System.Numerics;

namespace KinectMocap
{
    /// <summary>Refusals are results, not exceptions: <see cref="Success"/> is false, <see cref="Failure"/> says
    /// which check failed and <see cref="Message"/> what to do; the statistics reached so far are filled in
    /// (0 where not reached). Residuals are metres, over the inlier joint pairs, unweighted.</summary>
    public sealed class CalibrationResult
    {
        /// <summary>Good: every ~2 s block's refitted transform within 0.5° and 2 cm (of B's origin) of the whole
        /// take's, 75% inliers and 150 frames (5 s) used.</summary>
        public const double GoodBlockDegrees = 0.5;
        public const double GoodBlockMetres = 0.02;
        public const double GoodInlierShare = 0.75;
        public const int GoodFrames = 150;

        /// <summary>Usable: blocks within 1.5° and 6 cm, 60% inliers and 60 frames (2 s at 30 Hz) used.</summary>
        public const double UsableBlockDegrees = 1.5;
        public const double UsableBlockMetres = 0.06;
        public const double UsableInlierShare = 0.6;
        public const int UsableFrames = 60;

        internal CalibrationResult()
        {
        }

        public bool Success => Failure == CalibrationFailure.None;

        public CalibrationFailure Failure { get; internal set; }

        /// <summary>One line for the user: the refusal's reason and remedy, or a summary of the fit.</summary>
        public string Message { get; internal set; } = string.Empty;

        /// <summary>B's capture space into A's: a_point = Transform.TransformPoint(b_point), i.e. sensor B's pose in
        /// sensor A's capture space. Identity when refused before a fit.</summary>
        public RigidPose Transform { get; internal set; } = RigidPose.Identity;

        public double RmsResidual { get; internal set; }

        /// <summary>The inlier distance τ the fit settled on, metres: the settings' <c>InlierThreshold</c> or, on noisier
        /// data, twice the median joint-pair distance (up to <c>MaxInlierThreshold</c>).</summary>
        public double InlierThreshold { get; internal set; }

        public double MedianResidual { get; internal set; }

        /// <summary>Inlier joint pairs over the usable ones (in the labelling chosen per frame), 0..1.</summary>
        public double InlierShare { get; internal set; }

        public int InlierJoints { get; internal set; }

        /// <summary>Median distance (m) over every usable joint pair, outliers included: what tells a right clock
        /// from a wrong one (a wrong clock pairs different instants, and no transform brings them together).</summary>
        internal double PairMedian { get; set; }

        /// <summary>Frames of B with an A frame within half a frame and enough joints usable in both.</summary>
        public int PairedFrames { get; internal set; }

        /// <summary>Paired frames that contributed at least one inlier to the final fit.</summary>
        public int FramesUsed { get; internal set; }

        /// <summary>Used frames in which B's left/right labels had to be swapped to match A's.</summary>
        public int SwappedFrames { get; internal set; }

        /// <summary>Standard deviations (m) of the inlier A joints along the principal axes, largest first.</summary>
        public Vector3 PrincipalSpreads { get; internal set; }

        /// <summary>The largest rotation (degrees) between the whole take's transform and one refitted on a block of
        /// about 2 s of the paired frames (CalibrationConsistency); NaN when the take is too short to cut.</summary>
        public double BlockDegrees { get; internal set; } = double.NaN;

        /// <summary>The largest move (m) of B's origin between the whole take's transform and a block's; NaN when not measured.</summary>
        public double BlockMetres { get; internal set; } = double.NaN;

        /// <summary>Blocks compared for <see cref="BlockDegrees"/> and <see cref="BlockMetres"/>; 0 when not measured.</summary>
        public int Blocks { get; internal set; }

        /// <summary>RANSAC cost of the best transform over that of the best one at least 20° away, 0..1
        /// (0: no rival; near 1: two transforms fit equally well).</summary>
        public double Ambiguity { get; internal set; }

        public CalibrationQuality Quality => Success ? Grade(BlockDegrees, BlockMetres, InlierShare, FramesUsed) : CalibrationQuality.Poor;

        /// <summary>Good: blocks within 0.5° and 2 cm, inliers ≥ 75%, ≥ 150 frames; Usable: within 1.5° and 6 cm, ≥ 60%,
        /// ≥ 60 frames; else Poor. Blocks not measured (NaN: a take too short to cut) grade at most Usable. Not the
        /// residual: that measures the sensors' noise (36 mm for the exact transform at 1.6 cm per axis, 90 mm with a
        /// noisier view from behind), where the blocks measure how firmly the data fix the transform (a clock a few
        /// frames off during a turn leaves the residual as it is and moves the blocks by degrees).</summary>
        public static CalibrationQuality Grade(double blockDegrees, double blockMetres, double inlierShare, int framesUsed)
        {
            bool measured = !double.IsNaN(blockDegrees) && !double.IsNaN(blockMetres);
            if (measured && blockDegrees <= GoodBlockDegrees && blockMetres <= GoodBlockMetres && inlierShare >= GoodInlierShare && framesUsed >= GoodFrames)
                return CalibrationQuality.Good;
            if ((!measured || blockDegrees <= UsableBlockDegrees && blockMetres <= UsableBlockMetres) && inlierShare >= UsableInlierShare && framesUsed >= UsableFrames)
                return CalibrationQuality.Usable;
            return CalibrationQuality.Poor;
        }
    }
}
