// Calibration from the performer's own body: the rigid transform from one Kinect v2's capture space into
// another's, from two recordings of the same performance, with no board or markers.
using System;
using System.Globalization;

namespace KinectMocap
{
    /// <summary>Offline (allocates; O(frames × joints) per RANSAC hypothesis). Pure: thread-safe for
    /// different inputs. Bad or unsuitable input gives a refused <see cref="CalibrationResult"/>, never an
    /// exception; only null arguments and out-of-range settings throw (ArgumentNullException,
    /// ArgumentOutOfRangeException). The method is described in Documentation~/calibration.md.</summary>
    public static class SensorCalibrator
    {
        /// <summary>Finds B's pose in A's capture space from frames of one performer seen by both.
        /// <paramref name="clock"/>: B's clock against A's, the one convention of fusion, the CLI and the hub:
        /// <c>B ticks = OffsetTicks + Rate · A ticks</c>, so the offset is B's clock reading minus A's at the same
        /// instant (default: the identity, synchronised clocks). <see cref="ClockEstimator"/> finds it from the
        /// motion when it is unknown.</summary>
        public static CalibrationResult Calibrate(BodyRecording reference, BodyRecording other, ClockModel clock = default, CalibrationSettings? settings = null)
        {
            if (reference == null)
                throw new ArgumentNullException(nameof(reference));
            if (other == null)
                throw new ArgumentNullException(nameof(other));
            var s = (settings ?? new CalibrationSettings()).Validated();
            var result = new CalibrationResult();
            var inv = CultureInfo.InvariantCulture;
            if (!IsKinectV2(reference.JointSet) || !IsKinectV2(other.JointSet))
                return Refuse(result, CalibrationFailure.UnsupportedJointSet,
                    $"body calibration needs two Kinect v2 recordings (25 joints); got {reference.JointSet.Name} and {other.JointSet.Name}");

            var pairs = CalibrationPairs.Build(reference, other, clock, s.MinConfidence, s.MinJointsPerFrame);
            result.PairedFrames = pairs.Count;
            if (pairs.Count < s.MinPairedFrames)
                return Refuse(result, CalibrationFailure.TooFewPairedFrames,
                    $"only {pairs.Count} frames of B pair with A (at least {s.MinPairedFrames} are needed, each with " +
                    $"{s.MinJointsPerFrame} joints Tracked in both): {Span(reference, ClockModel.Identity)} for A, {Span(other, clock)} " +
                    $"for B on A's clock with B's clock offset (B − A) {(clock.OffsetTicks / 1e4).ToString("0.###", inv)} ms; " +
                    $"{pairs.FramesWithBody} frames of B have a body. Check the clock offset and that both sensors see the performer.");

            var fit = Ransac(pairs, s, out var pose, out double bestCost, out double rivalCost);
            if (fit == null)
                return Refuse(result, CalibrationFailure.NoConsistentFit,
                    $"no sample of frames fitted a rigid transform within {mm(Math.Min(s.MaxInlierThreshold, s.InlierThreshold * 3.375f))} mm " +
                    "under either left/right labelling: the recordings do not show the same motion at the same time (wrong take, " +
                    "wrong clock offset, or a mangled skeleton)");
            pose = fit.Refine(pose);
            fit = Widened(pairs, s, fit, ref pose);
            result.Transform = pose;
            result.InlierThreshold = fit.Threshold;
            result.PairMedian = fit.MedianDistance(pose);
            if (CalibrationConsistency.Measure(pairs, s, fit.Threshold, pose, out double blockDegrees, out double blockMetres, out int blocks))
            {
                result.BlockDegrees = blockDegrees;
                result.BlockMetres = blockMetres;
                result.Blocks = blocks;
            }
            fit.Statistics(pose, result);
            result.Ambiguity = double.IsPositiveInfinity(rivalCost) || rivalCost <= 0 ? 0.0 : Math.Min(1.0, bestCost / rivalCost);

            string mm(double metres) => (metres * 1000).ToString("0.0", inv);
            if (result.InlierShare < s.MinInlierShare)
                return Refuse(result, CalibrationFailure.NoConsistentFit,
                    $"the best transform fits only {(result.InlierShare * 100).ToString("0", inv)}% of the joint pairs within " +
                    $"{mm(fit.Threshold)} mm (at least {(s.MinInlierShare * 100).ToString("0", inv)}% are needed) under either " +
                    "left/right labelling: the sensors do not see the same consistent body (wrong take or clock offset, or one " +
                    "sensor sees only the back and the SDK mangles the skeleton)");
            var spread = result.PrincipalSpreads;
            if (spread.Z < s.MinPrincipalSpread)
                return Refuse(result, CalibrationFailure.TooLittleMotion,
                    $"the joints span too thin a volume to fix the transform: principal spreads {mm(spread.X)} × {mm(spread.Y)} × " +
                    $"{mm(spread.Z)} mm (standard deviations), the thinnest below {mm(s.MinPrincipalSpread)} mm " +
                    $"({(spread.Y < s.MinPrincipalSpread ? "nearly collinear" : "nearly planar")}); the performer must move: " +
                    "walk on the spot, turn, reach towards and away from the sensors for 10 s or more");
            if (result.Ambiguity > s.MaxAmbiguity)
                return Refuse(result, CalibrationFailure.AmbiguousFit,
                    $"two transforms more than 20° apart fit about equally well (cost ratio {result.Ambiguity.ToString("0.00", inv)}): " +
                    "the front/back of the body cannot be told apart; have the performer face between the sensors and move");
            if (result.Blocks > 0 && (result.BlockDegrees > s.MaxBlockDegrees || result.BlockMetres > s.MaxBlockMetres))
                return Refuse(result, CalibrationFailure.InconsistentFit,
                    $"parts of the take want different transforms: refitted on {result.Blocks} blocks of about " +
                    $"{CalibrationConsistency.BlockFrames / 30} s, one lies {result.BlockDegrees.ToString("0.0", inv)}° and " +
                    $"{mm(result.BlockMetres)} mm from the whole take's (at most {s.MaxBlockDegrees.ToString("0.#", inv)}° and " +
                    $"{mm(s.MaxBlockMetres)} mm allowed): most likely a wrong clock offset (during a turn it looks like a " +
                    "rotation about the performer); give the offset with --clock, or record livelier motion");
            result.Message = $"fits {result.InlierJoints} joint pairs in {result.FramesUsed} of {result.PairedFrames} paired frames " +
                             $"({(result.InlierShare * 100).ToString("0", inv)}% inliers within {mm(fit.Threshold)} mm), residual " +
                             $"RMS {mm(result.RmsResidual)} mm, median {mm(result.MedianResidual)} mm, " +
                             $"B's labels swapped in {result.SwappedFrames} frames, blocks of about 2 s within " +
                             $"{result.BlockDegrees.ToString("0.00", inv)}° and {mm(result.BlockMetres)} mm: {result.Quality}";
            return result;
        }

        /// <summary>RANSAC at the settings' inlier distance, widened ×1.5 up to three times while no sample fits
        /// (noisy views: three frames from behind at ×3 noise fit with an RMS near 8 cm); null when none fits.</summary>
        private static CalibrationFit? Ransac(CalibrationPairs pairs, CalibrationSettings s, out RigidPose pose, out double bestCost, out double rivalCost)
        {
            float tau = s.InlierThreshold;
            for (int attempt = 0; attempt < 4; attempt++, tau = Math.Min(s.MaxInlierThreshold, tau * 1.5f))
            {
                var fit = new CalibrationFit(pairs, s, tau);
                if (fit.TryRansac(out pose, out bestCost, out rivalCost))
                    return fit;
            }
            pose = RigidPose.Identity;
            bestCost = rivalCost = double.PositiveInfinity;
            return null;
        }

        /// <summary>The fit again with τ at twice the noise's median joint-pair distance (about 3σ per axis,
        /// <see cref="CalibrationFit.NoiseDistance"/>: the frame-to-frame part, so a wrong clock's slowly changing
        /// misfit does not count), when that is wider: a fixed τ tuned to front-on noise would drop most of a noisier view's joints and refuse, or keep
        /// only its luckiest ones. Only by more than a quarter: on front-on noise τ stays the settings' 6 cm (a
        /// nudge to 6.6 cm moved a steady turn's fit along its clock/rotation valley by 2°). Up to three rounds, τ in [InlierThreshold, MaxInlierThreshold]; never narrower.</summary>
        internal static CalibrationFit Widened(CalibrationPairs pairs, CalibrationSettings s, CalibrationFit fit, ref RigidPose pose)
        {
            for (int round = 0; round < 3; round++)
            {
                float wanted = (float)Math.Min(s.MaxInlierThreshold, Math.Max(s.InlierThreshold, NoiseScale * fit.NoiseDistance(pose)));
                if (!(wanted > fit.Threshold * 1.25f))
                    break;
                fit = new CalibrationFit(pairs, s, wanted);
                pose = fit.Refine(pose);
            }
            return fit;
        }

        /// <summary>τ over the median joint-pair distance: a 3D Gaussian's median distance is 1.54σ, so τ = 2·median ≈ 3σ.</summary>
        private const double NoiseScale = 2.0;

        private static CalibrationResult Refuse(CalibrationResult result, CalibrationFailure failure, string message)
        {
            result.Failure = failure;
            result.Message = message;
            return result;
        }

        private static bool IsKinectV2(JointSet set) =>
            set.Count == CalibrationPairs.Joints && string.Equals(set.Name, JointSets.KinectV2.Name, StringComparison.Ordinal);

        /// <summary>"0.000..9.967 s" of a recording's timestamps read on A's clock through <paramref name="clock"/>.</summary>
        private static string Span(BodyRecording recording, ClockModel clock)
        {
            if (recording.Frames.Count == 0)
                return "no frames";
            long lo = long.MaxValue, hi = long.MinValue;
            foreach (var f in recording.Frames)
            {
                lo = Math.Min(lo, f.Timestamp);
                hi = Math.Max(hi, f.Timestamp);
            }
            var inv = CultureInfo.InvariantCulture;
            return $"{(clock.ToReference(lo) / BodyFrame.TicksPerSecond).ToString("0.000", inv)}..{(clock.ToReference(hi) / BodyFrame.TicksPerSecond).ToString("0.000", inv)} s";
        }
    }
}
