// Calibration when the sensors' clocks are unknown: the clock offset (and drift) estimated from the motion
// with ClockEstimator, then the pose; then the clock again with that pose (ClockForPose, which fuse uses too).
using System;
using System.Collections.Generic;

namespace KinectMocap
{
    /// <summary>What <see cref="Estimated"/> or <see cref="Given"/> found: the pose (or the refusal) and the clock it paired the frames with.
    /// Offline; allocates.</summary>
    public sealed class ClockedCalibration
    {
        private const int MaxRounds = 3;
        private const int Candidates = 4;
        private const double SamePeriod = 1.03;
        private const double FullOverlap = 0.75;
        private const int ValleyFrames = 8;
        private const double ValleyGain = 0.7;
        private const double ValleyMedian = 1.01;
        private const double ValleyCloser = 0.97;

        private ClockedCalibration(CalibrationResult result, ClockModel clock, ClockEstimate? estimate)
        {
            Result = result;
            Clock = clock;
            Estimate = estimate;
        }

        /// <summary>B's pose in A's capture space, or the refusal.</summary>
        public CalibrationResult Result { get; }

        /// <summary>B's clock against A's (B ticks = offset + rate · A ticks: the offset is B's reading minus A's).</summary>
        public ClockModel Clock { get; }

        /// <summary>The motion estimate behind <see cref="Clock"/>; null when the clock was given.</summary>
        public ClockEstimate? Estimate { get; }

        /// <summary>With a given clock: <see cref="SensorCalibrator.Calibrate"/> as is.</summary>
        public static ClockedCalibration Given(BodyRecording reference, BodyRecording other, ClockModel clock, CalibrationSettings? settings = null) =>
            new ClockedCalibration(SensorCalibrator.Calibrate(reference, other, clock, settings), clock, null);

        /// <summary>With the clock unknown: calibrate at up to 4 candidate clocks of the unposed motion signature
        /// (<see cref="ClockEstimator"/>) and 2 of the swap-free rigid scan round its best (<see cref="RigidClockScan"/>),
        /// keep the success whose frames the fit brings closest (calibration.md, "Clocks unknown"); then up to three
        /// rounds of <see cref="ClockForPose(BodyRecording, BodyRecording, RigidPose, ClockEstimator, CalibrationSettings)"/>
        /// with the calibrated pose and calibrating again, until the clock moves by under 0.1 ms, keeping the round whose
        /// clock lies closest to the clock its pose was fitted at. The clock returned
        /// is always ClockForPose of the pose returned: what <c>fuse --clock auto</c> computes with the rig. Throws MocapFormatException
        /// when the recordings share too little motion to estimate the clock; a fit it cannot trust is a refused
        /// result (InconsistentFit), never a wrong one graded Good.</summary>
        public static ClockedCalibration Estimated(BodyRecording reference, BodyRecording other, ClockEstimator? estimator = null, CalibrationSettings? settings = null)
        {
            if (reference == null)
                throw new ArgumentNullException(nameof(reference));
            if (other == null)
                throw new ArgumentNullException(nameof(other));
            estimator ??= new ClockEstimator();
            var candidates = new List<ClockEstimate>(estimator.UnposedCandidates(reference, other, Candidates));
            // The signature's peaks can all miss (a steady turn seen side-on through noisy views): the rigid fit of
            // the swap-free points, scanned round the best peak, adds its own two best instants.
            long frame = Math.Max(1, reference.NominalRate.TicksOfFrame(1));
            foreach (double offset in RigidClockScan.Candidates(reference, other, candidates[0].Clock.OffsetTicks, 2, settings ?? new CalibrationSettings()))
            {
                bool known = false;
                foreach (var c in candidates)
                    known |= Math.Abs(c.Clock.OffsetTicks - offset) < frame;
                if (!known)
                    candidates.Add(new ClockEstimate(ClockModel.FromOffset(offset), 0.0, 0.0, 0));
            }
            var estimate = candidates[0];
            var result = SensorCalibrator.Calibrate(reference, other, estimate.Clock, settings);
            // A periodic motion correlates nearly as well a stride (or a turn) off: the candidate whose frames a
            // rigid transform brings closest together wins; candidates within 3% of that are the same motion a
            // whole period off, and the best-correlated of them (the first) is kept.
            var results = new List<CalibrationResult> { result };
            int mostPaired = Fitted(result) ? result.PairedFrames : 0;
            for (int c = 1; c < candidates.Count; c++)
            {
                var r = SensorCalibrator.Calibrate(reference, other, candidates[c].Clock, settings);
                results.Add(r);
                if (Fitted(r))
                    mostPaired = Math.Max(mostPaired, r.PairedFrames);
            }
            // Only candidates that pair about as much of the take as the best-paired one compete: a clock that
            // pairs a few seconds of the ends can fit them closely by chance.
            // Successes first: along a turn's clock/rotation valley a wrong instant can fit as closely as the right
            // one, but its blocks disagree.
            bool chosen = false;
            for (int pass = 0; pass < 2 && !chosen; pass++)
            {
                double lowest = double.PositiveInfinity;
                for (int c = 0; c < results.Count; c++)
                    if ((pass == 1 ? Fitted(results[c]) : results[c].Success) && results[c].PairedFrames >= FullOverlap * mostPaired)
                        lowest = Math.Min(lowest, results[c].PairMedian);
                for (int c = 0; c < results.Count && !chosen; c++)
                    if ((pass == 1 ? Fitted(results[c]) : results[c].Success) && results[c].PairMedian <= SamePeriod * lowest &&
                        results[c].PairedFrames >= FullOverlap * mostPaired)
                    {
                        estimate = candidates[c];
                        result = results[c];
                        chosen = true;
                    }
            }
            // The pose and the clock each sharpen the other: a clock a frame off pairs moving joints a frame
            // apart and skews the pose; a better pose lets positions pin the clock. Two or three rounds settle.
            // Each round pairs a pose with ClockForPose of that pose, the clock `fuse --clock auto` computes from the
            // rig file; the round kept is the (successful) one whose clock lies closest to the clock its pose was fitted at (a
            // settled round's lies within 0.1 ms). Through noisy side-on views of a turn the posed estimate can jump
            // 90 ms for one pose, and the next round's pose would be fitted at that wrong clock.
            var calibratedAt = estimate.Clock;
            ClockedCalibration? kept = null;
            double keptMiss = double.PositiveInfinity;
            for (int round = 0; round <= MaxRounds && Fitted(result); round++)
            {
                var posed = ClockForPose(reference, other, result.Transform, estimator, settings, out var again);
                double miss = Math.Abs(posed.Clock.OffsetTicks - calibratedAt.OffsetTicks);
                // A success before a refusal (an inconsistent fit the rounds went on to correct).
                if (kept == null || result.Success && !kept.Result.Success || result.Success == kept.Result.Success && miss < keptMiss)
                {
                    kept = new ClockedCalibration(result, posed.Clock, posed);
                    keptMiss = miss;
                }
                if (!Fitted(again) || Same(posed.Clock, calibratedAt, reference.DurationTicks))
                    break;
                calibratedAt = posed.Clock;
                result = again;
            }
            if (kept != null)
                return kept;
            return new ClockedCalibration(result, estimate.Clock, estimate);
        }

        /// <summary>B's clock given B's pose in A's space: <see cref="ClockEstimator.Estimate"/> with that pose, then the
        /// clock within ±8 frames at which the take's 2 s blocks agree best (a steady turn's clock/rotation valley,
        /// which the posed estimate cannot leave), kept when it calibrates with blocks agreeing 30% better and a median
        /// pair distance no more than 1% worse, or with blocks agreeing better and a median pair distance 3% smaller.
        /// What <c>fuse --clock auto</c> computes with a rig's pose, and the clock <see cref="Estimated"/> returns with
        /// the pose it returns. Throws MocapFormatException when the takes share too little motion.</summary>
        public static ClockEstimate ClockForPose(BodyRecording reference, BodyRecording other, RigidPose pose, ClockEstimator? estimator = null,
            CalibrationSettings? settings = null)
        {
            if (reference == null)
                throw new ArgumentNullException(nameof(reference));
            if (other == null)
                throw new ArgumentNullException(nameof(other));
            return ClockForPose(reference, other, pose, estimator ?? new ClockEstimator(), settings, out _);
        }

        /// <summary><see cref="ClockForPose(BodyRecording, BodyRecording, RigidPose, ClockEstimator, CalibrationSettings)"/>,
        /// with the calibration at the clock it returns.</summary>
        private static ClockEstimate ClockForPose(BodyRecording reference, BodyRecording other, RigidPose pose, ClockEstimator estimator,
            CalibrationSettings? settings, out CalibrationResult calibrated)
        {
            var posed = estimator.Estimate(reference, RigidPose.Identity, other, pose);
            calibrated = SensorCalibrator.Calibrate(reference, other, posed.Clock, settings);
            // Also when the fit grades Good: a steady turn's valley can hold a clock 10 ms off with a pose graded Good
            // (0.8°, 3.5 cm off for a sensor at 90°).
            if (!Fitted(calibrated))
                return posed;
            var valley = ValleyScan(reference, other, calibrated, posed.Clock, settings);
            if (valley == null)
                return posed;
            var better = SensorCalibrator.Calibrate(reference, other, valley.Value, settings);
            // Kept only when the blocks agree clearly better at no cost in fit: on a motion whose torso barely
            // moves (a squat, a wave seen from behind) the blocks hardly depend on the clock, and their noise
            // alone would otherwise drag the clock hundreds of milliseconds off. Or when the blocks agree better
            // and the pairs lie clearly (3%) closer: the valley's far side, which the refinement's local refit
            // from the valley's pose does not reach.
            if (better.Success && better.PairMedian <= ValleyMedian * calibrated.PairMedian &&
                (!calibrated.Success || better.BlockDegrees < ValleyGain * calibrated.BlockDegrees ||
                 better.BlockDegrees < calibrated.BlockDegrees && better.PairMedian < ValleyCloser * calibrated.PairMedian))
            {
                calibrated = better;
                return new ClockEstimate(valley.Value, posed.Score, posed.OverlapSeconds, posed.DriftWindows);
            }
            return posed;
        }

        /// <summary>The clock within ±<see cref="ValleyFrames"/> frames (whole frames, then quarter frames within one
        /// of the best) at which the blocks of the take agree best, the pose refitted from <paramref name="fitted"/>'s
        /// at each; null when no trial beats the clock as it is. During a steady turn a clock error and a rotation
        /// about the performer trade off at an equal residual (the valley the posed estimate cannot leave: its
        /// position refinement looks ±2 frames along a flat cost), but the blocks disagree by the turning speed's
        /// changes times the clock error: the one signal that points back to the right instant.</summary>
        private static ClockModel? ValleyScan(BodyRecording reference, BodyRecording other, CalibrationResult fitted, ClockModel clock, CalibrationSettings? settings)
        {
            var s = (settings ?? new CalibrationSettings()).Validated();
            double frame = Math.Max(1, reference.NominalRate.TicksOfFrame(1));
            float tau = (float)fitted.InlierThreshold;
            double Blocks(double shiftFrames)
            {
                var trial = new ClockModel(clock.OffsetTicks + shiftFrames * frame, clock.Rate > 0 ? clock.Rate : 1.0);
                var pairs = CalibrationPairs.Build(reference, other, trial, s.MinConfidence, s.MinJointsPerFrame);
                if (pairs.Count < s.MinPairedFrames)
                    return double.PositiveInfinity;
                var fit = new CalibrationFit(pairs, s, tau);
                var pose = fit.Refine(fitted.Transform);
                return CalibrationConsistency.Measure(pairs, s, tau, pose, out double degrees, out _, out _) ? degrees : double.PositiveInfinity;
            }
            double current = double.IsNaN(fitted.BlockDegrees) ? double.PositiveInfinity : fitted.BlockDegrees;
            double best = current, bestShift = 0;
            for (int k = -ValleyFrames; k <= ValleyFrames; k++)
            {
                double b = k == 0 ? current : Blocks(k);
                if (b < best)
                {
                    best = b;
                    bestShift = k;
                }
            }
            double centre = bestShift;
            for (int q = -3; q <= 3; q++)
            {
                if (q == 0)
                    continue;
                double b = Blocks(centre + q * 0.25);
                if (b < best)
                {
                    best = b;
                    bestShift = centre + q * 0.25;
                }
            }
            return bestShift == 0 ? (ClockModel?)null : new ClockModel(clock.OffsetTicks + bestShift * frame, clock.Rate > 0 ? clock.Rate : 1.0);
        }


        /// <summary>Whether the calibration found a transform worth refining the clock with: a success, or a fit
        /// whose blocks disagree (the signature of a clock a few frames off during a turn, which the posed
        /// clock estimate can then correct; if it does not, the refusal stands).</summary>
        private static bool Fitted(CalibrationResult r) => r.Success || r.Failure == CalibrationFailure.InconsistentFit;

        /// <summary>Whether two clocks agree within 0.1 ms over a take of <paramref name="spanTicks"/>.</summary>
        private static bool Same(ClockModel x, ClockModel y, long spanTicks)
        {
            const double sameTicks = 1_000;
            double span = Math.Max(Math.Abs((double)spanTicks), 1.0);
            return Math.Abs(x.OffsetTicks - y.OffsetTicks) <= sameTicks && Math.Abs(x.ToSensor(span) - y.ToSensor(span)) <= sameTicks;
        }
    }
}
