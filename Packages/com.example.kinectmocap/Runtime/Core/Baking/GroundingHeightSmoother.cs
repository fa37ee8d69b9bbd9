// Smooths, over a take, how far the grounding moves the hips from where the performer's pelvis puts them
// (zero lag), so the leftover noise of the lowest ankle or foot joint does not move the whole body.
using System;

namespace KinectMocap
{
    /// <summary>Offline, over a whole take: offsets in metres, times in seconds. The offset is the grounded
    /// hips height less the pelvis's own height (Kinect SpineBase, scaled as the solver scales it): a jump or
    /// a crouch is in the pelvis height, so what is left changes only as the leg pose changes the difference
    /// of proportions, and slowly; a low fixed cutoff takes out the noise without flattening a jump. Runs of
    /// consecutive frames with an offset (NaN: none) and no gap over <see cref="MaxGapSeconds"/> are smoothed
    /// separately, in place.</summary>
    internal static class GroundingHeightSmoother
    {
        /// <summary>Cutoff of the offset's smoothing (Hz). Measured on the hop, kick and walk at 1.5 cm (seeds 1-2):
        /// 1, 2 and 3 Hz leave the same jitter within 0.01x the truth's; 1 Hz lets the hop's flight overshoot most.</summary>
        public const double CutoffHz = 2.0;

        /// <summary>First-order stages each way.</summary>
        private const int Stages = 2;

        /// <summary>Half-width of the lift envelope's bumps (seconds): 0.1-0.35 s measured alike, 0.2 s taken.</summary>
        public const double LiftHalfWidthSeconds = 0.2;

        /// <summary>A longer gap between frames (seconds) starts a new, separately smoothed run.</summary>
        public const double MaxGapSeconds = 1.0;

        /// <summary>Smooths <paramref name="offsets"/> (one per frame, NaN where there is none) in place.</summary>
        public static void Smooth(float[] offsets, double[] seconds)
        {
            int n = offsets.Length;
            int start = 0;
            while (start < n)
            {
                if (float.IsNaN(offsets[start]))
                {
                    start++;
                    continue;
                }
                int end = start + 1;
                while (end < n && !float.IsNaN(offsets[end]) && seconds[end] > seconds[end - 1]
                       && seconds[end] - seconds[end - 1] <= MaxGapSeconds)
                    end++;
                SmoothRun(offsets, seconds, start, end);
                start = end;
            }
        }

        /// <summary>Replaces <paramref name="lift"/> (metres, ≥ 0, per frame; how far a frame must go up so no
        /// foot is under the floor) with a smooth envelope over it: the highest of raised-cosine bumps, one per
        /// frame, as high as its lift and <see cref="LiftHalfWidthSeconds"/> wide on each side. Every frame gets
        /// at least its own lift, and a lift of a few frames ramps in and out instead of stepping.</summary>
        public static void Envelope(float[] lift, double[] seconds)
        {
            int n = lift.Length;
            var envelope = new float[n];
            double half = LiftHalfWidthSeconds;
            for (int j = 0; j < n; j++)
            {
                if (!(lift[j] > 0f))
                    continue;
                for (int i = j; i >= 0 && seconds[j] - seconds[i] < half; i--)
                    envelope[i] = Math.Max(envelope[i], Bump(lift[j], (seconds[j] - seconds[i]) / half));
                for (int i = j + 1; i < n && seconds[i] - seconds[j] < half; i++)
                    envelope[i] = Math.Max(envelope[i], Bump(lift[j], (seconds[i] - seconds[j]) / half));
            }
            Array.Copy(envelope, lift, n);
        }

        private static float Bump(float height, double x) => (float)(height * 0.5 * (1.0 + Math.Cos(Math.PI * x)));

        /// <summary>Zero-phase low-pass of one run in place: two first-order stages (time constant 1 / (2π
        /// <see cref="CutoffHz"/>), coefficients from each step's own dt) run forwards, then the same backwards;
        /// the response is 1 / (1 + (f / CutoffHz)²)². Each pass starts at its first sample, so a constant
        /// offset is kept exactly. No scratch: the take's grounding runs at the bake's peak memory.</summary>
        private static void SmoothRun(float[] offsets, double[] seconds, int start, int end)
        {
            if (end - start < 2)
                return;
            double tau = 1.0 / (2 * Math.PI * CutoffHz);
            for (int stage = 0; stage < Stages; stage++)
            {
                double y = offsets[start];
                for (int i = start + 1; i < end; i++)
                {
                    y += (1.0 - Math.Exp(-(seconds[i] - seconds[i - 1]) / tau)) * (offsets[i] - y);
                    offsets[i] = (float)y;
                }
                y = offsets[end - 1];
                for (int i = end - 2; i >= start; i--)
                {
                    y += (1.0 - Math.Exp(-(seconds[i + 1] - seconds[i]) / tau)) * (offsets[i] - y);
                    offsets[i] = (float)y;
                }
            }
        }
    }
}
