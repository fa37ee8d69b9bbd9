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
        /// <summary>Whole frames either side of the lowest cost that the trough's parabola is fitted through.</summary>
        private const int FitFrames = 2;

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
            // Whole frames only, over ±RadiusFrames and one frame beyond for the fit. Every whole-frame trial pairs B
            // with A at the same fraction between A's frames, so A's interpolated noise is the same at each; at a
            // fractional trial the interpolation averages A's noise down (to half its variance midway), a dip in the
            // cost one frame apart that outweighs a slow motion's shallow trough (a squat's minimum sat a third of a
            // frame off, 11 ms).
            int radius = (int)RadiusFrames;
            int span = radius + FitFrames - 1;
            var costs = new double[2 * span + 1];
            for (int k = -span; k <= span; k++)
            {
                costs[k + span] = Cost(k, k == 0);
                if (double.IsNaN(costs[k + span]))
                    return offset;
            }
            int best = span - radius;
            for (int i = best + 1; i <= span + radius; i++)
                if (costs[i] < costs[best])
                    best = i;
            if (best == span - radius || best == span + radius || double.IsInfinity(costs[best]))
                return offset;
            // Least-squares parabola v = p + q x + r x² through the whole-frame costs within FitFrames of the lowest:
            // its vertex is the sub-frame offset, unbiased by the interpolation, and more points steady it.
            var parabola = new ParabolaFit();
            for (int x = -FitFrames; x <= FitFrames; x++)
            {
                int i = best + x;
                if (i >= 0 && i < costs.Length && !double.IsInfinity(costs[i]))
                    parabola.Add(x, costs[i]);
            }
            double vertex = 0.0;
            if (parabola.Count >= 3 && parabola.TryFit(out double q, out double r) && r > 0)
                vertex = Math.Max(-1.0, Math.Min(1.0, -q / (2 * r)));
            return offset + (best - span + vertex) * stepTicks;
        }
    }
}
