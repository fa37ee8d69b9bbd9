// The knobs of body calibration (SensorCalibrator): joint selection, RANSAC, refusal and grading thresholds.
using System;

namespace KinectMocap
{
    /// <summary>Distances in metres. Defaults are documented in Documentation~/calibration.md with why.
    /// <see cref="SensorCalibrator"/> copies and checks the values when it starts.</summary>
    [Serializable]
    public sealed class CalibrationSettings
    {
        /// <summary>A joint counts only when it is Tracked in both sensors with at least this confidence in each.</summary>
        public float MinConfidence = 0.5f;

        /// <summary>A joint pair is an inlier when the transformed B joint lies within this of the A joint: 6 cm.
        /// The simulator's default noise at 2.5 m (σ 1.6 cm per axis per sensor) puts about 90% of true
        /// pairs inside; real Kinect v2 view-dependent bias is of the same order.</summary>
        public float InlierThreshold = 0.06f;

        /// <summary>The widest inlier distance the calibrator may adopt, metres: 0.2. τ starts at
        /// <see cref="InlierThreshold"/>; when no RANSAC sample fits within it, it grows ×1.5 up to three times,
        /// and after the fit it follows the data: twice the median joint-pair distance (about 3σ per axis for
        /// Gaussian noise, 97% of true pairs), so noisier views (side-on, from behind) keep their joints. Below a
        /// wrong left/right labelling's misplacement (15–40 cm) by design.</summary>
        public float MaxInlierThreshold = 0.2f;

        /// <summary>RANSAC rounds; each samples <see cref="SampleFrames"/> frames and tries every labelling of them.</summary>
        public int Iterations = 200;

        /// <summary>Frames per RANSAC sample (1..4): 2^n labelling combinations are fitted per round.</summary>
        public int SampleFrames = 3;

        /// <summary>Seeds the RANSAC sampling, so a calibration repeats exactly.</summary>
        public int Seed = 1;

        /// <summary>Refusal: fewer paired frames than this (60 = 2 s at 30 Hz).</summary>
        public int MinPairedFrames = 60;

        /// <summary>A paired frame needs at least this many joints usable in both sensors.</summary>
        public int MinJointsPerFrame = 6;

        /// <summary>Refusal: the smallest principal spread (standard deviation along the covariance's thinnest
        /// axis) of the inlier joints over the take, in the reference sensor's space, below this: 6 cm. A person
        /// standing still is a slab about 5.5 cm thick; marching on the spot gives 10 cm, turning 13 cm, squats
        /// 20 cm (simulated 1.75 m mannequin, calibration.md). One held pose samples the sensors' view-dependent
        /// bias once, where a moving body averages it. (7 cm until a wave seen from behind, 6.8 cm, was refused.)</summary>
        public float MinPrincipalSpread = 0.06f;

        /// <summary>Refusal: fewer than this share of the usable joint pairs are inliers.</summary>
        public float MinInlierShare = 0.5f;

        /// <summary>Refusal: a transform at least 20° away fits with a RANSAC cost within this ratio of the best's
        /// (cost ratio best/rival above this value).</summary>
        public float MaxAmbiguity = 0.85f;

        /// <summary>Refusal (InconsistentFit): a block of about 2 s of the paired frames, refitted on its own, lies more
        /// than this many degrees from the whole take's transform: 3. Noise alone moves a block by 0.2–1.3° (calibration.md).</summary>
        public float MaxBlockDegrees = 3f;

        /// <summary>Refusal (InconsistentFit): a block's refit moves B's origin by more than this, metres: 0.15
        /// (noise alone: 0.7–5.5 cm).</summary>
        public float MaxBlockMetres = 0.15f;

        /// <summary>Weighted refits on the inliers after RANSAC (labelling and inliers re-chosen each time).</summary>
        public int RefineIterations = 4;

        /// <summary>A copy, after checking every value; throws ArgumentOutOfRangeException naming the field.</summary>
        public CalibrationSettings Validated()
        {
            Check(MinConfidence >= 0f && MinConfidence <= 1f, nameof(MinConfidence), "must be in [0, 1]");
            Check(InlierThreshold > 0f && InlierThreshold <= 1f, nameof(InlierThreshold), "must be in (0, 1] m");
            Check(MaxInlierThreshold >= InlierThreshold && MaxInlierThreshold <= 1f, nameof(MaxInlierThreshold), "must be in [InlierThreshold, 1] m");
            Check(Iterations >= 1 && Iterations <= 100000, nameof(Iterations), "must be in [1, 100000]");
            Check(SampleFrames >= 1 && SampleFrames <= 4, nameof(SampleFrames), "must be in [1, 4]");
            Check(MinPairedFrames >= 1, nameof(MinPairedFrames), "must be >= 1");
            Check(MinJointsPerFrame >= 3 && MinJointsPerFrame <= 25, nameof(MinJointsPerFrame), "must be in [3, 25]");
            Check(MinPrincipalSpread >= 0f && MinPrincipalSpread < 10f, nameof(MinPrincipalSpread), "must be in [0, 10) m");
            Check(MinInlierShare >= 0f && MinInlierShare <= 1f, nameof(MinInlierShare), "must be in [0, 1]");
            Check(MaxAmbiguity > 0f && MaxAmbiguity <= 1f, nameof(MaxAmbiguity), "must be in (0, 1]");
            Check(MaxBlockDegrees > 0f && MaxBlockDegrees <= 180f, nameof(MaxBlockDegrees), "must be in (0, 180]");
            Check(MaxBlockMetres > 0f && MaxBlockMetres <= 100f, nameof(MaxBlockMetres), "must be in (0, 100] m");
            Check(RefineIterations >= 0 && RefineIterations <= 100, nameof(RefineIterations), "must be in [0, 100]");
            return (CalibrationSettings)MemberwiseClone();
        }

        private static void Check(bool ok, string field, string problem)
        {
            if (!ok)
                throw new ArgumentOutOfRangeException(field, "CalibrationSettings." + field + " " + problem);
        }
    }
}
