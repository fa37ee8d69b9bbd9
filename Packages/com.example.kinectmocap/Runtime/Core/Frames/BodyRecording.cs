// A whole recording held in memory: frames in time order, as a file reader returns them.
using System;
using System.Collections.Generic;

namespace KinectMocap
{
    public sealed class BodyRecording
    {
        public BodyRecording(JointSet jointSet, FrameRate nominalRate, string sourceName)
        {
            JointSet = jointSet ?? throw new ArgumentNullException(nameof(jointSet));
            NominalRate = nominalRate;
            SourceName = sourceName ?? string.Empty;
        }

        /// <summary>The joint set of every frame.</summary>
        public JointSet JointSet { get; }

        /// <summary>Frames in the order recorded. Timestamps are kept exactly as the sensor gave them:
        /// strictly increasing, but not evenly spaced (real sensors drop and jitter frames).</summary>
        public List<BodyFrame> Frames { get; } = new List<BodyFrame>();

        /// <summary>The rate the sensor aimed for (30/1 for Kinect v2), not a promise about the timestamps.</summary>
        public FrameRate NominalRate { get; set; }

        /// <summary>Where the frames came from (a file path or a stream name), for messages.</summary>
        public string SourceName { get; set; }

        /// <summary>Seconds from the first frame's timestamp to the last one's; 0 with fewer than two frames.</summary>
        public double Duration => (double)DurationTicks / BodyFrame.TicksPerSecond;

        /// <summary>100-ns ticks from the first frame's timestamp to the last one's.</summary>
        public long DurationTicks => Frames.Count < 2 ? 0 : Frames[Frames.Count - 1].Timestamp - Frames[0].Timestamp;

        /// <summary>Appends a new, empty frame of this recording's joint set at <paramref name="timestamp"/> (100-ns ticks).</summary>
        public BodyFrame AddFrame(long timestamp)
        {
            var frame = new BodyFrame(JointSet, 1) { Timestamp = timestamp };
            Frames.Add(frame);
            return frame;
        }

        /// <summary>How many frames the sensor dropped, judged against <see cref="NominalRate"/>: a gap longer
        /// than 1.5 nominal intervals counts as round(gap / interval) - 1 missing frames. Jitter within
        /// half an interval is not a drop.</summary>
        public int CountDroppedFrames() => CountDroppedFrames(new RecordingFrames(this));

        /// <summary><see cref="CountDroppedFrames()"/> of any frame sequence (its timestamps only).</summary>
        internal static int CountDroppedFrames(IFrameSequence frames)
        {
            var rate = frames.NominalRate;
            double interval = (double)BodyFrame.TicksPerSecond * rate.Denominator / rate.Numerator;
            long missing = 0;
            for (int i = 1; i < frames.Count; i++)
            {
                long gap = frames.Timestamp(i) - frames.Timestamp(i - 1);
                if (gap > 1.5 * interval)
                    missing += (long)Math.Round(gap / interval) - 1;
            }
            return missing > int.MaxValue ? int.MaxValue : (int)missing;
        }

        /// <summary>How many joint samples (joints of the set, over every body of every frame) have <paramref name="state"/>.</summary>
        public int CountJointSamples(JointTrackingState state)
        {
            int count = 0;
            int joints = JointSet.Count;
            foreach (var frame in Frames)
            {
                for (int b = 0; b < frame.BodyCount; b++)
                {
                    var states = frame.Bodies[b].States;
                    for (int j = 0; j < joints; j++)
                        if (states[j] == state)
                            count++;
                }
            }
            return count;
        }
    }
}
