// What fusion made of one instant: the fused bodies in the reference space, and which sensors each body
// and each joint came from.
using System;

namespace KinectMocap
{
    /// <summary>Reused storage: <see cref="SensorFusion.Fuse"/> overwrites it every call. Per-joint confidence
    /// (0..1) is in each fused body's <see cref="Body.Confidences"/>; contributor masks have bit k set for
    /// sensor k (the index in the fusion's sensor list, up to 32 sensors).</summary>
    public sealed class FusedFrame
    {
        private readonly uint[] _bodyMasks = new uint[BodyFrame.MaxBodies];
        private readonly uint[] _jointMasks = new uint[BodyFrame.MaxBodies * Body.MaxJoints];

        public FusedFrame()
            : this(JointSets.KinectV2)
        {
        }

        public FusedFrame(JointSet jointSet)
        {
            Frame = new BodyFrame(jointSet ?? throw new ArgumentNullException(nameof(jointSet)));
        }

        /// <summary>The fused bodies, reference space (capture space of sensor 0's pose target); Timestamp is the
        /// reference-clock instant that was fused, SensorId the reference sensor's.</summary>
        public BodyFrame Frame { get; }

        /// <summary>The face vote's chosen sensor, or -1 (weighted fusion, or no sensor had a frame).</summary>
        public int ChosenSensor { get; internal set; } = -1;

        /// <summary>Sensors that contributed to fused body <paramref name="body"/> (any joint).</summary>
        public uint BodyContributors(int body) => _bodyMasks[body];

        /// <summary>Sensors whose position of <paramref name="joint"/> went into fused body <paramref name="body"/>.</summary>
        public uint JointContributors(int body, int joint) => _jointMasks[body * Body.MaxJoints + joint];

        /// <summary>All sensors that contributed to any body of the frame.</summary>
        public uint FrameContributors
        {
            get
            {
                uint mask = 0;
                for (int b = 0; b < Frame.BodyCount; b++)
                    mask |= _bodyMasks[b];
                return mask;
            }
        }

        internal void Clear()
        {
            Frame.Clear();
            ChosenSensor = -1;
            Array.Clear(_bodyMasks, 0, _bodyMasks.Length);
            Array.Clear(_jointMasks, 0, _jointMasks.Length);
        }

        internal void SetJointContributors(int body, int joint, uint mask)
        {
            _jointMasks[body * Body.MaxJoints + joint] = mask;
            _bodyMasks[body] |= mask;
        }

        internal void AddBodyContributors(int body, uint mask) => _bodyMasks[body] |= mask;

        /// <summary>The joint masks, body b's at [b * Body.MaxJoints, ...): for a caller that sets a body's joints in a
        /// loop and its body mask once (<see cref="AddBodyContributors"/>), so the loop carries no read-modify-write
        /// of one word through memory.</summary>
        internal uint[] JointMasks => _jointMasks;
    }
}
