// One tracked person in one frame. Storage is fixed-size and reused: the per-frame path fills it
// in place and allocates nothing.
using System;
using System.Numerics;

namespace KinectMocap
{
    public sealed class Body
    {
        /// <summary>Room for the largest joint set (Azure Kinect's 32).</summary>
        public const int MaxJoints = 32;

        private readonly Vector3[] _positions = new Vector3[MaxJoints];
        private readonly JointTrackingState[] _states = new JointTrackingState[MaxJoints];
        private readonly float[] _confidences = new float[MaxJoints];
        private readonly Quaternion[] _orientations = new Quaternion[MaxJoints];

        /// <summary>The sensor's id for this person; a new one after the sensor loses them.</summary>
        public ulong TrackingId { get; set; }

        public bool IsTracked { get; set; }

        /// <summary>Joint positions in capture space (metres, left-handed, +Y up, sensor at the origin
        /// looking along +Z), indexed by the frame's joint set.</summary>
        public Vector3[] Positions => _positions;

        public JointTrackingState[] States => _states;

        /// <summary>Per-joint confidence in [0, 1]. Sources that report only tracking states fill it
        /// with <see cref="ConfidenceOf"/>; fusion writes its own.</summary>
        public float[] Confidences => _confidences;

        /// <summary>Absolute joint orientations in capture space, valid only where
        /// <see cref="HasOrientations"/> is set; Kinect v2 leaves leaf joints at zero (invalid).</summary>
        public Quaternion[] Orientations => _orientations;

        public bool HasOrientations { get; set; }

        public HandState LeftHand { get; set; }

        public HandState RightHand { get; set; }

        /// <summary>Whether the face tracker saw this person's face in this frame (the two-sensor vote).</summary>
        public bool FaceDetected { get; set; }

        /// <summary>The default confidence of a tracking state: Tracked 1, Inferred 0.5, NotTracked 0.</summary>
        public static float ConfidenceOf(JointTrackingState state) =>
            state == JointTrackingState.Tracked ? 1f : state == JointTrackingState.Inferred ? 0.5f : 0f;

        /// <summary>Sets one joint's position and state, with the state's default confidence.</summary>
        public void SetJoint(int joint, Vector3 position, JointTrackingState state)
        {
            _positions[joint] = position;
            _states[joint] = state;
            _confidences[joint] = ConfidenceOf(state);
        }

        public void Clear()
        {
            ClearFlags();
            Array.Clear(_positions, 0, MaxJoints);
            Array.Clear(_states, 0, MaxJoints);
            Array.Clear(_confidences, 0, MaxJoints);
            Array.Clear(_orientations, 0, MaxJoints);
        }

        /// <summary><see cref="Clear"/> for a caller that then writes the position, state and confidence of every
        /// joint below <paramref name="overwritten"/> (0..MaxJoints): those are left as they are, so they are not
        /// stored twice; everything else ends as Clear leaves it.</summary>
        internal void ClearAllBut(int overwritten)
        {
            ClearFlags();
            for (int j = overwritten; j < MaxJoints; j++)
            {
                _positions[j] = Vector3.Zero;
                _states[j] = JointTrackingState.NotTracked;
                _confidences[j] = 0f;
            }
            Array.Clear(_orientations, 0, MaxJoints);
        }

        private void ClearFlags()
        {
            TrackingId = 0;
            IsTracked = false;
            HasOrientations = false;
            LeftHand = HandState.Unknown;
            RightHand = HandState.Unknown;
            FaceDetected = false;
        }

        public void CopyFrom(Body other)
        {
            TrackingId = other.TrackingId;
            IsTracked = other.IsTracked;
            HasOrientations = other.HasOrientations;
            LeftHand = other.LeftHand;
            RightHand = other.RightHand;
            FaceDetected = other.FaceDetected;
            Array.Copy(other._positions, _positions, MaxJoints);
            Array.Copy(other._states, _states, MaxJoints);
            Array.Copy(other._confidences, _confidences, MaxJoints);
            Array.Copy(other._orientations, _orientations, MaxJoints);
        }
    }
}
