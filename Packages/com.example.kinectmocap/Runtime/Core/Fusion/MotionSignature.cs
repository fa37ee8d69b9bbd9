// A few motion signals of one recording on an even grid of its own clock, chosen so two sensors watching the
// same person see the same curves: independent of where each sensor stands and of the back-view label swap.
using System;
using System.Numerics;

namespace KinectMocap
{
    /// <summary>Channels (each smoothed over 5 samples, then zero mean and unit variance, NaN where unknown):
    /// the turning rate of the hip and shoulder lines (undirected, so a label swap does not show), the hips'
    /// vertical speed, the distance between the hands, the wrists' and the ankles' mean height over the hips,
    /// the mean speed of the left/right midpoints and the head, and cos 2θ, sin 2θ of the undirected hip and
    /// shoulder line's angle θ in the reference space (sharp for turns; they need the poses' yaw to be about
    /// right). Heights use the pose's up (reference +Y). Each channel carries a weight, the autocorrelation of
    /// its raw values <see cref="WeightLag"/> samples apart, clamped to [0, 1]: motion is smooth over that span and sensor
    /// noise is not, so a channel that is mostly noise (a height that never changes) counts for nothing. The
    /// body followed is, per frame, the one with the most joints seen. Offline; allocates.</summary>
    internal sealed class MotionSignature
    {
        public const int Channels = 8;

        /// <summary>Channels from this one on (cos 2θ, sin 2θ) depend on the pose's yaw; those before do not.</summary>
        public const int FirstHeadingChannel = 6;

        /// <summary>Samples apart at which a channel's autocorrelation gives its weight: 2 (1/15 s). Motion is smooth
        /// over that span and sensor noise is not; a longer lag would read a fast periodic motion as noise (at 5
        /// samples the half-stride of marching on the spot, 0.55 s, correlates negatively and its channels
        /// counted for nothing). Two samples, not one, because resampling B onto A's grid interpolates
        /// neighbouring frames, which correlates consecutive samples' noise.</summary>
        private const int WeightLag = 2;
        private const int Span = 2;

        /// <summary>Half the span (samples) of the turning rate: 5 (1/3 s). The hip and shoulder line's angle is
        /// noisy (1.5 cm per joint is about 3° of line), and over ±2 samples its rate was mostly noise (weight
        /// 0.29 on a 60°/s turn, too little to use); it is the one yaw-free channel a turn on the spot has.</summary>
        private const int TurnSpan = 5;

        /// <summary>A channel with a lower weight is left out: 0.15. (0.3 left marching on the spot seen from behind
        /// at three times the noise with no channel at all; the weights scale each channel's say anyway.)</summary>
        private const double MinWeight = 0.15;

        private static readonly KinectV2Joint[] s_points =
        {
            KinectV2Joint.SpineBase, KinectV2Joint.HipLeft, KinectV2Joint.HipRight, KinectV2Joint.ShoulderLeft, KinectV2Joint.ShoulderRight,
            KinectV2Joint.HandLeft, KinectV2Joint.HandRight, KinectV2Joint.WristLeft, KinectV2Joint.WristRight,
            KinectV2Joint.AnkleLeft, KinectV2Joint.AnkleRight, KinectV2Joint.ElbowLeft, KinectV2Joint.ElbowRight,
            KinectV2Joint.KneeLeft, KinectV2Joint.KneeRight, KinectV2Joint.Head,
        };

        public MotionSignature(BodyRecording recording, RigidPose pose, long stepTicks)
        {
            StepTicks = stepTicks;
            StartTicks = recording.Frames.Count > 0 ? recording.Frames[0].Timestamp : 0;
            Count = recording.Frames.Count < 2 ? recording.Frames.Count : (int)(recording.DurationTicks / stepTicks) + 1;
            Values = new float[Channels][];
            Usable = new bool[Channels];
            Weights = new double[Channels];
            int points = s_points.Length;
            var p = new Vector3[Count * points];
            // Per point and sample: seen at all (Tracked or Inferred). Each channel needs only its own points, so a
            // sensor behind the performer, whose view of the hands comes and goes, still gives the hip, turning
            // and height channels (requiring all 16 points left 103 of 247 samples of a walk seen from behind).
            var seen = new bool[Count * points];
            var stream = new AlignedStream(recording, ClockModel.Identity);
            var frame = new BodyFrame(recording.JointSet);
            for (int i = 0; i < Count; i++)
            {
                if (!stream.TrySample(StartTicks + i * stepTicks, frame))
                    continue;
                var body = Busiest(frame);
                if (body == null)
                    continue;
                for (int q = 0; q < points; q++)
                {
                    int j = (int)s_points[q];
                    seen[i * points + q] = body.States[j] != JointTrackingState.NotTracked;
                    p[i * points + q] = pose.TransformPoint(body.Positions[j]);
                }
            }
            for (int c = 0; c < Channels; c++)
            {
                Values[c] = new float[Count];
                for (int i = 0; i < Count; i++)
                    Values[c][i] = float.NaN;
            }
            Vector3 P(int i, int q) => p[i * points + q];
            // Whether points [first, last] are all seen at sample i.
            bool Seen(int i, int first, int last)
            {
                if (i < 0 || i >= Count)
                    return false;
                for (int q = first; q <= last; q++)
                    if (!seen[i * points + q])
                        return false;
                return true;
            }
            for (int i = Span; i + Span < Count; i++)
            {
                float dt = 2 * Span * stepTicks / (float)BodyFrame.TicksPerSecond;
                if (Seen(i - TurnSpan, 1, 4) && Seen(i + TurnSpan, 1, 4))
                {
                    var before = Line(P(i - TurnSpan, 1) - P(i - TurnSpan, 2) + P(i - TurnSpan, 3) - P(i - TurnSpan, 4));
                    var after = Line(P(i + TurnSpan, 1) - P(i + TurnSpan, 2) + P(i + TurnSpan, 3) - P(i + TurnSpan, 4));
                    if (Vector2.Dot(before, after) < 0f)
                        after = -after;
                    Values[0][i] = MathF.Atan2(before.X * after.Y - before.Y * after.X, Vector2.Dot(before, after)) / (dt * TurnSpan / Span);
                }
                if (Seen(i - Span, 0, 0) && Seen(i + Span, 0, 0))
                    Values[1][i] = (P(i + Span, 0).Y - P(i - Span, 0).Y) / dt;
                if (Seen(i, 5, 6))
                    Values[2][i] = Vector3.Distance(P(i, 5), P(i, 6));
                if (Seen(i, 7, 8) && Seen(i, 0, 0))
                    Values[3][i] = 0.5f * (P(i, 7).Y + P(i, 8).Y) - P(i, 0).Y;
                if (Seen(i, 9, 10) && Seen(i, 0, 0))
                    Values[4][i] = 0.5f * (P(i, 9).Y + P(i, 10).Y) - P(i, 0).Y;
                if (Seen(i - Span, 5, 15) && Seen(i + Span, 5, 15))
                {
                    float speed = Vector3.Distance(P(i + Span, 15), P(i - Span, 15));
                    for (int q = 5; q < 15; q += 2)
                        speed += Vector3.Distance(P(i + Span, q) + P(i + Span, q + 1), P(i - Span, q) + P(i - Span, q + 1)) * 0.5f;
                    Values[5][i] = speed / 6f / dt;
                }
                if (Seen(i, 1, 4))
                {
                    var line = Line(P(i, 1) - P(i, 2) + P(i, 3) - P(i, 4));
                    float angle = 2f * MathF.Atan2(line.Y, line.X);
                    if (line != Vector2.Zero)
                    {
                        Values[6][i] = MathF.Cos(angle);
                        Values[7][i] = MathF.Sin(angle);
                    }
                }
            }
            for (int c = 0; c < Channels; c++)
            {
                Weights[c] = Math.Max(0.0, Math.Min(1.0, Autocorrelation(Values[c], WeightLag)));
                Usable[c] = Normalise(Values[c]) && Weights[c] >= MinWeight;
            }
        }

        /// <summary>Sensor-clock time of sample 0, ticks.</summary>
        public long StartTicks { get; }

        public long StepTicks { get; }

        public int Count { get; }

        public float[][] Values { get; }

        /// <summary>How much of each channel's variation is motion rather than noise, 0..1.</summary>
        public double[] Weights { get; }

        /// <summary>Whether the channel varies enough (and is known often enough) to compare.</summary>
        public bool[] Usable { get; }

        /// <summary>Channel <paramref name="c"/> at fractional sample <paramref name="x"/> (linear), NaN outside or unknown.</summary>
        public float At(int c, double x)
        {
            if (x < 0 || x > Count - 1)
                return float.NaN;
            int i = (int)x;
            double u = x - i;
            var v = Values[c];
            if (i + 1 >= Count)
                return v[i];
            return (float)(v[i] + (v[i + 1] - v[i]) * u);
        }

        private static Body? Busiest(BodyFrame frame)
        {
            Body? best = null;
            int most = -1;
            for (int b = 0; b < frame.BodyCount; b++)
            {
                var body = frame.Bodies[b];
                if (!body.IsTracked)
                    continue;
                int n = 0;
                for (int j = 0; j < 25; j++)
                    if (body.States[j] != JointTrackingState.NotTracked)
                        n++;
                if (n > most)
                {
                    most = n;
                    best = body;
                }
            }
            return best;
        }

        private static Vector2 Line(Vector3 side)
        {
            var v = new Vector2(side.X, side.Z);
            float l = v.Length();
            return l > 1e-6f ? v / l : Vector2.Zero;
        }

        private static double Autocorrelation(float[] v, int lag)
        {
            double sum = 0, sum2 = 0;
            int n = 0;
            foreach (float x in v)
                if (!float.IsNaN(x))
                {
                    sum += x;
                    sum2 += (double)x * x;
                    n++;
                }
            if (n < 20)
                return 0.0;
            double mean = sum / n, variance = sum2 / n - mean * mean;
            if (!(variance > 1e-12))
                return 0.0;
            double cross = 0;
            int m = 0;
            for (int i = 0; i + lag < v.Length; i++)
                if (!float.IsNaN(v[i]) && !float.IsNaN(v[i + lag]))
                {
                    cross += (v[i] - mean) * (v[i + lag] - mean);
                    m++;
                }
            return m > 0 ? cross / m / variance : 0.0;
        }

        /// <summary>Moving average over 5 known samples, then zero mean and unit variance; false when the
        /// channel has under 20 known samples or no variation.</summary>
        private static bool Normalise(float[] v)
        {
            int n = v.Length;
            var smooth = new float[n];
            double sum = 0, sum2 = 0;
            int known = 0;
            for (int i = 0; i < n; i++)
            {
                smooth[i] = float.NaN;
                if (float.IsNaN(v[i]))
                    continue;
                float s = 0f;
                int m = 0;
                for (int d = -2; d <= 2; d++)
                    if (i + d >= 0 && i + d < n && !float.IsNaN(v[i + d]))
                    {
                        s += v[i + d];
                        m++;
                    }
                smooth[i] = s / m;
                sum += smooth[i];
                sum2 += (double)smooth[i] * smooth[i];
                known++;
            }
            if (known < 20)
                return false;
            double mean = sum / known;
            double sd = Math.Sqrt(Math.Max(0.0, sum2 / known - mean * mean));
            if (!(sd > 1e-6))
                return false;
            for (int i = 0; i < n; i++)
                v[i] = float.IsNaN(smooth[i]) ? float.NaN : (float)((smooth[i] - mean) / sd);
            return true;
        }
    }
}
