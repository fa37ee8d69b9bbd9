// Where a fuser writes a fused frame: the frame (bodies with confidences) and which sensors made each joint.
using System;

namespace KinectMocap.Hub
{
    internal sealed class FusedOutput
    {
        /// <summary>The fused frame, in capture space; SensorId is the reference sensor's id.</summary>
        public BodyFrame Frame { get; } = new BodyFrame();

        /// <summary>Per body and joint (index body * Body.MaxJoints + joint): bit s set when sensor s contributed.</summary>
        public uint[] JointContributors { get; } = new uint[BodyFrame.MaxBodies * Body.MaxJoints];

        /// <summary>Bit s set when sensor s contributed to any joint.</summary>
        public uint Contributors { get; set; }

        /// <summary>One sensor's frame unchanged, every joint it sees credited to it alone.</summary>
        public void SetFromOneSensor(BodyFrame frame, int sensorId)
        {
            Frame.CopyFrom(frame);
            uint bit = 1u << sensorId;
            Array.Clear(JointContributors, 0, JointContributors.Length);
            int joints = frame.JointSet.Count;
            for (int b = 0; b < frame.BodyCount; b++)
            {
                var states = frame.Bodies[b].States;
                for (int j = 0; j < joints; j++)
                    JointContributors[b * Body.MaxJoints + j] = states[j] != JointTrackingState.NotTracked ? bit : 0;
            }
            Contributors = bit;
        }
    }
}
