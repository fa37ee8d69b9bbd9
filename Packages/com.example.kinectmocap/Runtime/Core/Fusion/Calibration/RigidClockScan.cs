// Clock candidates from the rigid fit itself: B's clock shifted in steps, the frames paired, and the points a
// back view's label swap cannot confuse (the spine, and the midpoint of each left/right pair) fitted with Horn's method.
using System;
using System.Collections.Generic;
using System.Numerics;

namespace KinectMocap
{
    /// <summary>For when the motion signature's peaks miss the right clock (a steady turn seen side-on with noisy
    /// views: every yaw-free channel is mostly noise, and the peaks fell 1.2 and 4.4 s off). At each trial offset
    /// within ±<see cref="RadiusSeconds"/> of a centre, in steps of <see cref="StepFrames"/> frames, the frames
    /// are paired as calibration pairs them and the swap-free points fitted by least squares, refitted once on the
    /// points within three times the median distance; the cost is the median distance after that refit. The
    /// right instant brings the bodies together; any other pairs two different poses. Offline; allocates;
    /// O(offsets × frames × 12 points).</summary>
    internal static class RigidClockScan
    {
        public const double RadiusSeconds = 2.0;
        public const int StepFrames = 2;

        private static readonly int[] s_midline =
        {
            (int)KinectV2Joint.SpineBase, (int)KinectV2Joint.SpineMid, (int)KinectV2Joint.Neck, (int)KinectV2Joint.Head, (int)KinectV2Joint.SpineShoulder,
        };

        private static readonly (int Left, int Right)[] s_sides =
        {
            ((int)KinectV2Joint.ShoulderLeft, (int)KinectV2Joint.ShoulderRight), ((int)KinectV2Joint.ElbowLeft, (int)KinectV2Joint.ElbowRight),
            ((int)KinectV2Joint.WristLeft, (int)KinectV2Joint.WristRight), ((int)KinectV2Joint.HipLeft, (int)KinectV2Joint.HipRight),
            ((int)KinectV2Joint.KneeLeft, (int)KinectV2Joint.KneeRight), ((int)KinectV2Joint.AnkleLeft, (int)KinectV2Joint.AnkleRight),
            ((int)KinectV2Joint.FootLeft, (int)KinectV2Joint.FootRight),
        };

        /// <summary>Up to <paramref name="count"/> offsets (ticks, B minus A) at the lowest local minima of the cost,
        /// lowest first, at least <see cref="ClockEstimator.PeakSeparationSeconds"/> apart.</summary>
        public static List<double> Candidates(BodyRecording reference, BodyRecording other, double centreTicks, int count, CalibrationSettings s)
        {
            long step = Math.Max(1, reference.NominalRate.TicksOfFrame(1)) * StepFrames;
            int steps = (int)(RadiusSeconds * BodyFrame.TicksPerSecond / step);
            var costs = new double[2 * steps + 1];
            for (int k = -steps; k <= steps; k++)
            {
                var pairs = CalibrationPairs.Build(reference, other, ClockModel.FromOffset(centreTicks + k * (double)step), s.MinConfidence, s.MinJointsPerFrame);
                costs[k + steps] = pairs.Count < s.MinPairedFrames ? double.PositiveInfinity : SwapFreeMedian(pairs);
            }
            int separation = Math.Max(1, (int)(ClockEstimator.PeakSeparationSeconds * BodyFrame.TicksPerSecond / step));
            var minima = new List<int>();
            for (int i = 0; i < costs.Length; i++)
            {
                if (double.IsInfinity(costs[i]))
                    continue;
                bool lowest = true;
                for (int d = -separation; d <= separation && lowest; d++)
                    if (d != 0 && i + d >= 0 && i + d < costs.Length && (costs[i + d] < costs[i] || costs[i + d] == costs[i] && d < 0))
                        lowest = false;
                if (lowest)
                    minima.Add(i);
            }
            minima.Sort((x, y) => costs[x].CompareTo(costs[y]));
            var offsets = new List<double>();
            for (int i = 0; i < minima.Count && offsets.Count < count; i++)
                offsets.Add(centreTicks + (minima[i] - steps) * (double)step);
            return offsets;
        }

        /// <summary>The median distance (m) of the swap-free points after a least-squares fit and one refit on
        /// the points within three medians; +∞ when they do not fix a rotation.</summary>
        internal static double SwapFreeMedian(CalibrationPairs pairs)
        {
            const int j = CalibrationPairs.Joints;
            var source = new List<Vector3>();
            var target = new List<Vector3>();
            var ca = pairs.ConfidenceA;
            var cb = pairs.ConfidenceB;
            for (int f = 0; f < pairs.Count; f++)
            {
                int o = f * j;
                foreach (int k in s_midline)
                    if (ca[o + k] > 0f && cb[o + k] > 0f)
                    {
                        source.Add(pairs.B[o + k]);
                        target.Add(pairs.A[o + k]);
                    }
                foreach (var (l, r) in s_sides)
                    if (ca[o + l] > 0f && ca[o + r] > 0f && cb[o + l] > 0f && cb[o + r] > 0f)
                    {
                        source.Add(0.5f * (pairs.B[o + l] + pairs.B[o + r]));
                        target.Add(0.5f * (pairs.A[o + l] + pairs.A[o + r]));
                    }
            }
            if (source.Count < 3)
                return double.PositiveInfinity;
            var src = source.ToArray();
            var dst = target.ToArray();
            var fit = RigidAlignment.Solve(src, dst);
            if (!fit.IsRotationUnique)
                return double.PositiveInfinity;
            double median = Median(src, dst, fit, out var distances);
            int n = 0;
            for (int i = 0; i < src.Length; i++)
                if (distances[i] <= 3 * median)
                {
                    src[n] = src[i];
                    dst[n] = dst[i];
                    n++;
                }
            if (n >= 3)
            {
                var refit = RigidAlignment.Solve(src.AsSpan(0, n), dst.AsSpan(0, n));
                if (refit.IsRotationUnique)
                    median = Median(source.ToArray(), target.ToArray(), refit, out _);
            }
            return median;
        }

        private static double Median(Vector3[] src, Vector3[] dst, RigidAlignment fit, out float[] distances)
        {
            distances = new float[src.Length];
            for (int i = 0; i < src.Length; i++)
                distances[i] = (fit.Apply(src[i]) - dst[i]).Length();
            var sorted = (float[])distances.Clone();
            Array.Sort(sorted);
            return sorted[sorted.Length / 2];
        }
    }
}
