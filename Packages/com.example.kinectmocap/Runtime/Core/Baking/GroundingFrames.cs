// What the foot grounding reads of each picked frame, kept once the picked frames are let go: the time, the
// floor and the performer's pelvis, ankles and feet (about 100 bytes a frame, against 430 for the picked frames).
using System.Numerics;

namespace KinectMocap
{
    internal sealed class GroundingFrames
    {
        /// <summary>The joints FootGrounding reads of a body (RetargetSolver.HeightAboveStanding, and the pelvis
        /// its smoothing measures from); a mirrored bake swaps them among themselves, so they are all it needs.</summary>
        private static readonly int[] Joints =
        {
            (int)KinectV2Joint.SpineBase, (int)KinectV2Joint.AnkleLeft, (int)KinectV2Joint.AnkleRight, (int)KinectV2Joint.FootLeft, (int)KinectV2Joint.FootRight,
        };

        private readonly long[] _timestamps;
        private readonly Vector4[] _floors;
        // 0 no body, 1 a body, 3 a body with IsTracked set.
        private readonly byte[] _body;
        private readonly Vector3[] _positions;
        private readonly JointTrackingState[] _states;
        private readonly BodyFrame _frame = new BodyFrame(JointSets.KinectV2, 1);

        public GroundingFrames(PickedFrames picked)
        {
            int n = picked.Count, stride = picked.Stride;
            _timestamps = new long[n];
            _floors = new Vector4[n];
            _body = new byte[n];
            _positions = new Vector3[n * Joints.Length];
            _states = new JointTrackingState[n * Joints.Length];
            var body = new Body();
            for (int i = 0; i < n; i++)
            {
                _timestamps[i] = picked.Timestamp(i);
                _floors[i] = picked.FloorPlane(i);
                if (!picked.Load(i, body))
                    continue;
                _body[i] = (byte)(body.IsTracked ? 3 : 1);
                for (int k = 0; k < Joints.Length; k++)
                {
                    _positions[i * Joints.Length + k] = picked.Positions[i * stride + Joints[k]];
                    _states[i * Joints.Length + k] = picked.States[i * stride + Joints[k]];
                }
            }
        }

        /// <summary>Frame <paramref name="i"/> as FootGrounding reads it: timestamp, floor and, where a body was
        /// picked, one body with its IsTracked flag and these joints (the rest NotTracked). One reused frame.</summary>
        public BodyFrame Frame(int i)
        {
            _frame.Clear();
            _frame.Timestamp = _timestamps[i];
            _frame.FloorPlane = _floors[i];
            if (_body[i] != 0)
            {
                var body = _frame.AddBody();
                body.IsTracked = _body[i] == 3;
                for (int k = 0; k < Joints.Length; k++)
                    body.SetJoint(Joints[k], _positions[i * Joints.Length + k], _states[i * Joints.Length + k]);
            }
            return _frame;
        }
    }
}
