// Sub-frame refinement of a clock offset once both sensors' poses are roughly known: the offset at which the
// two sensors' joints, paired by time and fitted rigidly, disagree least.
using System;

namespace KinectMocap
{
    /// <summary>The motion signature's correlation peak is broad on smooth motion (a slow turn), so it can sit a
    /// frame or two off; joint positions pin the instant far more tightly. (A wider search, ±6 frames, found
    /// spurious minima on a steady turn, where a clock error and a rotation about the performer trade off.) For each trial offset, whole frames within ±<see cref="RadiusFrames"/> and then quarter
    /// frames within a frame of the best, the frames are paired as calibration pairs them
    /// (<see cref="CalibrationPairs"/>), the pose is refitted from the given one (weighted Horn refits, the
    /// back-view labelling re-chosen per frame) and scored by the calibration's truncated cost per frame: a
    /// refit matters, since a lag during a turn looks like a small rotation that a fixed pose would blame on
    /// the clock. A parabola least-squares fitted through the costs within a frame of the lowest gives the offset.
    /// Offline; allocates; single-threaded.</summary>
    internal static class PositionAlignment
    {
        public const double RadiusFrames = 2.0;
        private const int StepsPerFrame = 4;

        /// <summary>The refined offset (ticks, B minus A), or the clock's own when the pose does not bring the
        /// bodies together (under half the joint pairs within the calibration's inlier distance: a wrong pose),
        /// the recordings are not Kinect v2 or pair too few frames, or the cost has no interior minimum.</summary>
        public static double Refine(BodyRecording reference, BodyRecording other, RigidPose otherInReference, ClockModel clock, long stepTicks)
        {
            double offset = clock.OffsetTicks;
            if (reference.JointSet.Count != CalibrationPairs.Joints || other.JointSet.Count != CalibrationPairs.Joints)
                return offset;
            var s = new CalibrationSettings();
            // τ as the calibration settled it for this pose and clock: twice the median pair distance.
            var atClock = CalibrationPairs.Build(reference, other, clock, s.MinConfidence, s.MinJointsPerFrame);
            if (atClock.Count < s.MinPairedFrames)
                return offset;
            var given = otherInReference;
            float tau = SensorCalibrator.Widened(atClock, s, new CalibrationFit(atClock, s), ref given).Threshold;
            double rate = clock.Rate > 0 ? clock.Rate : 1.0;
            var check = new CalibrationResult();
            // The truncated cost per paired frame with B's clock shifted by x frames and the pose refitted.
            double Cost(double x, bool checkInliers)
            {
                var trial = new ClockModel(offset + x * stepTicks, rate);
                var pairs = CalibrationPairs.Build(reference, other, trial, s.MinConfidence, s.MinJointsPerFrame);
                if (pairs.Count < s.MinPairedFrames)
                    return double.PositiveInfinity;
                var fit = new CalibrationFit(pairs, s, tau);
                var pose = fit.Refine(otherInReference);
                if (checkInliers)
                {
                    fit.Statistics(pose, check);
                    if (!(check.InlierShare >= s.MinInlierShare))
                        return double.NaN;
                }
                return fit.Cost(pose) / pairs.Count;
            }
            // Whole frames first over ±RadiusFrames, then quarter frames within a frame of the best.
            int radius = (int)RadiusFrames;
            var coarse = new double[2 * radius + 1];
            for (int k = -radius; k <= radius; k++)
            {
                coarse[k + radius] = Cost(k, k == 0);
                if (double.IsNaN(coarse[k + radius]))
                    return offset;
            }
            int bestFrame = 0;
            for (int i = 1; i < coarse.Length; i++)
                if (coarse[i] < coarse[bestFrame])
                    bestFrame = i;
            if (bestFrame == 0 || bestFrame == coarse.Length - 1 || double.IsInfinity(coarse[bestFrame]))
                return offset;
            double centre = bestFrame - radius;
            var costs = new double[2 * StepsPerFrame + 1];
            for (int x = -StepsPerFrame; x <= StepsPerFrame; x++)
                costs[x + StepsPerFrame] = x % StepsPerFrame == 0 ? coarse[bestFrame + x / StepsPerFrame] : Cost(centre + (double)x / StepsPerFrame, false);
            int best = 0;
            for (int i = 1; i < costs.Length; i++)
                if (costs[i] < costs[best])
                    best = i;
            // Least-squares parabola v = p + q x + r x² through the finite costs within a frame of the lowest:
            // the cost is flat near its minimum and noisy, so more points steady the vertex.
            var parabola = new ParabolaFit();
            for (int x = -StepsPerFrame; x <= StepsPerFrame; x++)
            {
                int i = best + x;
                if (i < 0 || i >= costs.Length || double.IsInfinity(costs[i]))
                    continue;
                parabola.Add(x, costs[i]);
            }
            double vertex = 0.0;
            if (parabola.Count >= 5 && parabola.TryFit(out double q, out double r) && r > 0)
                vertex = Math.Max(-StepsPerFrame, Math.Min(StepsPerFrame, -q / (2 * r)));
            return offset + (centre + (best - StepsPerFrame + vertex) / StepsPerFrame) * stepTicks;
        }
    }
}
