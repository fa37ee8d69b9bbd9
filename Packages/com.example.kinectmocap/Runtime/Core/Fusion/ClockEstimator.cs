// Finds a sensor's clock offset (and, on long takes, its drift) against the reference sensor from the
// recordings alone: cross-correlating motion signals both sensors see, then refining the peak.
using System;
using System.Collections.Generic;

namespace KinectMocap
{
    /// <summary>For takes recorded on PCs without a shared clock or hub. Both recordings are turned into
    /// <see cref="MotionSignature"/>s on the reference's frame grid; the offset is searched within
    /// <see cref="SearchSeconds"/> of the one that lines up the first frames (operators start recordings at
    /// about the same time, and a looping motion would otherwise match at every loop), scoring larger overlaps
    /// higher; the peak is refined by a parabola through the scores of the 9 nearest whole-frame offsets. When the overlap lasts at least <see cref="MinDriftSeconds"/>,
    /// the offset is measured again in 8 windows and a line fitted through them gives the drift. With the poses
    /// given, the offset is then refined from the joints themselves (<see cref="PositionAlignment"/>). Offline;
    /// allocates; single-threaded.</summary>
    public sealed class ClockEstimator
    {
        /// <summary>How far (s) from first-frame alignment the offset may lie: 30.</summary>
        public double SearchSeconds = 30;

        /// <summary>Shortest overlap (s) over which drift is measured: 120. Over shorter takes a 100 ppm drift
        /// moves the streams by under 12 ms, less than the offset's own uncertainty.</summary>
        public double MinDriftSeconds = 120;

        /// <summary>The clock of <paramref name="other"/> against <paramref name="reference"/>; the poses put
        /// both in one space so heights share an up direction (identity poses work for level sensors).
        /// Throws MocapFormatException when the recordings share too little motion to tell.</summary>
        public ClockEstimate Estimate(BodyRecording reference, RigidPose referencePose, BodyRecording other, RigidPose otherPose) =>
            Estimate(reference, referencePose, other, otherPose, true);

        /// <summary>The clock of <paramref name="other"/> against <paramref name="reference"/> before B's pose is
        /// known (what <c>calibrate</c> needs first): only the channels that do not depend on B's yaw (turning
        /// rate, hip speed, hand distance, heights, speed; heights assume level sensors), no position refinement.
        /// The heading channels are left out because with B's yaw guessed they are worse than none: a yaw 15° off
        /// reads, during a 60°/s turn, as a clock 250 ms off, and the calibration then absorbs that clock error as
        /// a rotation about the performer (8° and 35 cm for a sensor at 120°) that the posed estimate can no
        /// longer see. Re-estimate with the calibrated pose for the full estimate. Throws MocapFormatException
        /// like the posed overload.</summary>
        public ClockEstimate EstimateUnposed(BodyRecording reference, BodyRecording other) =>
            Estimate(reference, RigidPose.Identity, other, RigidPose.Identity, false, 1)[0];

        /// <summary>Up to <paramref name="count"/> candidate clocks before B's pose is known, best score first: the
        /// highest local maxima of the unposed score at least <see cref="PeakSeparationSeconds"/> apart, each
        /// refined as <see cref="EstimateUnposed"/> refines its one. A looping or periodic motion (a stride, a
        /// turn) scores nearly as high a period off; calibrating at each candidate tells them apart.</summary>
        internal IReadOnlyList<ClockEstimate> UnposedCandidates(BodyRecording reference, BodyRecording other, int count) =>
            Estimate(reference, RigidPose.Identity, other, RigidPose.Identity, false, count);

        /// <summary>Candidate peaks closer than this (s) are one peak: 0.25, under half a marching stride.</summary>
        public const double PeakSeparationSeconds = 0.25;

        private ClockEstimate Estimate(BodyRecording reference, RigidPose referencePose, BodyRecording other, RigidPose otherPose, bool posed) =>
            Estimate(reference, referencePose, other, otherPose, posed, 1)[0];

        private List<ClockEstimate> Estimate(BodyRecording reference, RigidPose referencePose, BodyRecording other, RigidPose otherPose, bool posed, int count)
        {
            if (reference == null)
                throw new ArgumentNullException(nameof(reference));
            if (other == null)
                throw new ArgumentNullException(nameof(other));
            var rate = reference.NominalRate;
            long step = Math.Max(1, rate.TicksOfFrame(1));
            var a = new MotionSignature(reference, referencePose, step);
            var b = new MotionSignature(other, otherPose, step);
            int channels = 0;
            for (int c = 0; c < (posed ? MotionSignature.Channels : MotionSignature.FirstHeadingChannel); c++)
                if (a.Usable[c] && b.Usable[c])
                    channels++;
            if (channels == 0 || a.Count < 30 || b.Count < 30)
                throw new MocapFormatException($"cannot estimate the clock offset of '{other.SourceName}' against '{reference.SourceName}': " +
                    "the recordings need at least a second of a tracked, moving body each (use a given offset instead)", other.SourceName);
            int minOverlap = Math.Max(30, (int)(0.3 * Math.Min(a.Count, b.Count)));
            int maxLag = (int)Math.Min(int.MaxValue / 2, SearchSeconds * BodyFrame.TicksPerSecond / step);
            int loLag = Math.Max(-maxLag, minOverlap - a.Count);
            int hiLag = Math.Min(maxLag, b.Count - minOverlap);
            var scores = new double[hiLag - loLag + 1];
            double top = double.NegativeInfinity;
            int bestLag = 0;
            for (int lag = loLag; lag <= hiLag; lag++)
            {
                double s = Score(a, b, lag, 0, a.Count, out int overlap, false, posed);
                scores[lag - loLag] = overlap >= minOverlap ? s : double.NegativeInfinity;
                if (overlap >= minOverlap && s > top)
                {
                    top = s;
                    bestLag = lag;
                }
            }
            if (double.IsNegativeInfinity(top))
                throw new MocapFormatException($"cannot estimate the clock offset of '{other.SourceName}': the recordings do not overlap by {minOverlap} frames within {SearchSeconds} s of their starts", other.SourceName);
            var found = new List<ClockEstimate> { Finish(reference, referencePose, other, otherPose, posed, a, b, bestLag, step) };
            if (count > 1)
            {
                int separation = Math.Max(1, (int)(PeakSeparationSeconds * BodyFrame.TicksPerSecond / step));
                var peaks = new List<int>();
                for (int i = 0; i < scores.Length; i++)
                {
                    if (double.IsNegativeInfinity(scores[i]) || i + loLag == bestLag)
                        continue;
                    bool peak = true;
                    for (int d = -separation; d <= separation && peak; d++)
                        if (d != 0 && i + d >= 0 && i + d < scores.Length && (scores[i + d] > scores[i] || scores[i + d] == scores[i] && d < 0))
                            peak = false;
                    if (peak && Math.Abs(i + loLag - bestLag) > separation)
                        peaks.Add(i);
                }
                peaks.Sort((x, y) => scores[y].CompareTo(scores[x]));
                for (int p = 0; p < peaks.Count && found.Count < count; p++)
                    found.Add(Finish(reference, referencePose, other, otherPose, posed, a, b, peaks[p] + loLag, step));
            }
            return found;
        }

        /// <summary>The estimate around one coarse peak: sub-frame refinement, drift on long overlaps, and with
        /// the poses given the position refinement.</summary>
        private ClockEstimate Finish(BodyRecording reference, RigidPose referencePose, BodyRecording other, RigidPose otherPose, bool posed,
            MotionSignature a, MotionSignature b, int bestLag, long step)
        {
            double best = double.NegativeInfinity;
            // The coarse score favours fuller overlaps, so its peak can sit a frame or two off; recentring the
            // fit on its own vertex removes the bias of a lopsided window.
            double tau = bestLag;
            for (int pass = 0; pass < 4; pass++)
            {
                double next = Refine(a, b, tau, 0, a.Count, posed, out best);
                bool settled = Math.Round(next) == Math.Round(tau);
                tau = next;
                if (settled && pass > 0)
                    break;
            }

            // sample i of a (reference time a0 + i step) meets sample i + tau of b (sensor time b0 + (i + tau) step).
            int first = Math.Max(0, (int)Math.Ceiling(-tau));
            int last = Math.Min(a.Count - 1, (int)Math.Floor(b.Count - 1 - tau));
            double overlapSeconds = Math.Max(0, last - first) * (double)step / BodyFrame.TicksPerSecond;
            var clock = ClockModel.FromOffset(b.StartTicks - a.StartTicks + tau * step);
            int windows = 0;
            if (overlapSeconds >= MinDriftSeconds)
            {
                const int count = 8;
                var sensor = new long[count];
                var refer = new long[count];
                int length = (last - first) / count;
                for (int w = 0; w < count; w++)
                {
                    int from = first + w * length;
                    double local = Refine(a, b, tau, from, from + length, posed, out _);
                    double centre = from + 0.5 * length;
                    refer[w] = a.StartTicks + (long)Math.Round(centre * step);
                    sensor[w] = b.StartTicks + (long)Math.Round((centre + local) * step);
                }
                clock = ClockModel.Fit(sensor, refer, out windows, 3.0, step / 4.0);
            }
            if (posed)
            {
                // Joint positions in the poses' common space pin the instant more tightly than the signature.
                double refined = PositionAlignment.Refine(reference, other, referencePose.Inverse * otherPose, clock, step);
                clock = new ClockModel(refined, clock.Rate > 0 ? clock.Rate : 1.0);
            }
            return new ClockEstimate(clock, best, overlapSeconds, windows);
        }

        /// <summary>Mean product over channels (weighted by both signatures' channel weights) and samples a[i]·b[i + lag] for i in [from, to), divided by the
        /// shorter signal's length (so a partial overlap scores less), or with <paramref name="perOverlap"/> by the
        /// samples compared (the correlation proper, which the refinement needs: the overlap's own slope would
        /// pull the peak towards the lag of fullest overlap).</summary>
        internal static double Score(MotionSignature a, MotionSignature b, double lag, int from, int to, out int overlap, bool perOverlap = false, bool headings = true)
        {
            double sum = 0, weights = 0;
            overlap = 0;
            int lo = Math.Max(from, (int)Math.Ceiling(-lag));
            int hi = Math.Min(to - 1, (int)Math.Floor(b.Count - 1 - lag));
            bool integral = lag == Math.Floor(lag);
            int channels = headings ? MotionSignature.Channels : MotionSignature.FirstHeadingChannel;
            for (int c = 0; c < channels; c++)
            {
                if (!a.Usable[c] || !b.Usable[c])
                    continue;
                double weight = a.Weights[c] * b.Weights[c];
                weights += weight;
                var va = a.Values[c];
                var vb = b.Values[c];
                int n = 0;
                double channel = 0;
                for (int i = lo; i <= hi; i++)
                {
                    float x = va[i];
                    float y = integral ? vb[i + (int)lag] : b.At(c, i + lag);
                    if (float.IsNaN(x) || float.IsNaN(y))
                        continue;
                    channel += x * y;
                    n++;
                }
                sum += weight * (perOverlap ? (n > 0 ? channel / n : 0.0) : channel);
                overlap = Math.Max(overlap, n);
            }
            int length = Math.Min(to - from, b.Count);
            if (perOverlap)
                return weights > 0 ? sum / weights : 0;
            return !(weights > 0) || length <= 0 ? 0 : sum / (weights * length);
        }

        /// <summary>The fractional lag near <paramref name="centre"/> where a parabola least-squares fitted to the
        /// scores at the integer lags within ±4 samples peaks (over samples [from, to) of a). The score's noise
        /// is piecewise linear between integer lags, so the arg-max of interpolated scores would stick to
        /// integers; the fit averages it out over the broad peak of a smooth motion.</summary>
        private static double Refine(MotionSignature a, MotionSignature b, double centre, int from, int to, bool headings, out double score)
        {
            const int radius = 4;
            int c0 = (int)Math.Round(centre);
            var fit = new ParabolaFit();
            score = double.NegativeInfinity;
            for (int d = -radius; d <= radius; d++)
            {
                double v = Score(a, b, c0 + d, from, to, out int overlap, true, headings);
                if (overlap == 0)
                    continue;
                score = Math.Max(score, v);
                fit.Add(d, v);
            }
            if (fit.Count < 3 || !fit.TryFit(out double q, out double r) || !(r < 0))
                return c0;
            double vertex = -q / (2 * r);
            return Math.Abs(vertex) <= radius ? c0 + vertex : c0;
        }
    }
}
