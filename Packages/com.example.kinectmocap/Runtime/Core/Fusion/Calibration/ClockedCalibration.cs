// Calibration when the sensors' clocks are unknown: the clock offset (and drift) estimated from the motion
// with ClockEstimator, exactly as fusion does, then the pose; then the clock again with that pose.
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

        /// <summary>With the clock unknown: <see cref="ClockEstimator.EstimateUnposed"/>, calibrate with that
        /// clock, then up to three rounds of <see cref="ClockEstimator.Estimate"/> with the calibrated pose (what
        /// <c>fuse --clock auto</c> computes with that pose) and calibrating again, until the clock moves by under
        /// 0.1 ms. Throws MocapFormatException when the recordings share too little motion to estimate the clock.</summary>
        public static ClockedCalibration Estimated(BodyRecording reference, BodyRecording other, ClockEstimator? estimator = null, CalibrationSettings? settings = null)
        {
            if (reference == null)
                throw new ArgumentNullException(nameof(reference));
            if (other == null)
                throw new ArgumentNullException(nameof(other));
            estimator ??= new ClockEstimator();
            var candidates = estimator.UnposedCandidates(reference, other, Candidates);
            var estimate = candidates[0];
            var result = SensorCalibrator.Calibrate(reference, other, estimate.Clock, settings);
            // A periodic motion correlates nearly as well a stride (or a turn) off: the candidate whose frames a
            // rigid transform brings closest together wins; candidates within 3% of that are the same motion a
            // whole period off, and the best-correlated of them (the first) is kept.
            var results = new List<CalibrationResult> { result };
            int mostPaired = Fitted(result) ? result.PairedFrames : 0;
            double bestMedian = double.PositiveInfinity;
            for (int c = 1; c < candidates.Count; c++)
            {
                var r = SensorCalibrator.Calibrate(reference, other, candidates[c].Clock, settings);
                results.Add(r);
                if (Fitted(r))
                    mostPaired = Math.Max(mostPaired, r.PairedFrames);
            }
            // Only candidates that pair about as much of the take as the best-paired one compete: a clock that
            // pairs a few seconds of the ends can fit them closely by chance.
            for (int c = 0; c < results.Count; c++)
                if (Fitted(results[c]) && results[c].PairedFrames >= FullOverlap * mostPaired)
                    bestMedian = Math.Min(bestMedian, results[c].PairMedian);
            for (int c = 0; c < results.Count; c++)
                if (Fitted(results[c]) && results[c].PairMedian <= SamePeriod * bestMedian && results[c].PairedFrames >= FullOverlap * mostPaired)
                {
                    estimate = candidates[c];
                    result = results[c];
                    break;
                }
            // The pose and the clock each sharpen the other: a clock a frame off pairs moving joints a frame
            // apart and skews the pose; a better pose lets positions pin the clock. Two or three rounds settle.
            for (int round = 0; round < MaxRounds && Fitted(result); round++)
            {
                var posed = estimator.Estimate(reference, RigidPose.Identity, other, result.Transform);
                if (Same(posed.Clock, estimate.Clock, reference.DurationTicks))
                {
                    estimate = posed;
                    break;
                }
                var again = SensorCalibrator.Calibrate(reference, other, posed.Clock, settings);
                if (!Fitted(again))
                    break;
                estimate = posed;
                result = again;
            }
            return new ClockedCalibration(result, estimate.Clock, estimate);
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
