// Bodies moved from a sensor's capture space into the reference space, and where a body faces there.
using System;
using System.Numerics;

namespace KinectMocap
{
    /// <summary>The reference space is the capture space of the reference sensor (a RigidPose per sensor maps
    /// its capture space into it). Its +Y is taken as up: the reference sensor stands level, or calibration
    /// has levelled it.</summary>
    internal static class ReferenceSpace
    {
        /// <summary>Copies <paramref name="from"/> into <paramref name="into"/> with positions and valid
        /// orientations moved by <paramref name="pose"/>; allocation-free.</summary>
        public static void Transform(Body from, RigidPose pose, Body into, int joints)
        {
            into.CopyFrom(from);
            var p = into.Positions;
            var q = into.Orientations;
            for (int j = 0; j < joints; j++)
            {
                p[j] = pose.TransformPoint(p[j]);
                if (q[j].LengthSquared() > Rotations.MinLengthSquared)
                    q[j] = pose.TransformRotation(q[j]);
            }
        }

        /// <summary>The horizontal unit direction the body faces as labelled (from the right-to-left lines of
        /// hips and shoulders, whichever are not NotTracked); false when neither line is usable.</summary>
        public static bool TryForward(Body body, out Vector3 forward) => TryForward(body.Positions, body.States, out forward);

        /// <summary><see cref="TryForward(Body, out Vector3)"/> of a body's joint arrays (positions in any space).</summary>
        public static bool TryForward(Vector3[] p, JointTrackingState[] s, out Vector3 forward)
        {
            var side = Vector3.Zero;
            if (s[(int)KinectV2Joint.HipLeft] != JointTrackingState.NotTracked && s[(int)KinectV2Joint.HipRight] != JointTrackingState.NotTracked)
                side += Horizontal(p[(int)KinectV2Joint.HipLeft] - p[(int)KinectV2Joint.HipRight]);
            if (s[(int)KinectV2Joint.ShoulderLeft] != JointTrackingState.NotTracked && s[(int)KinectV2Joint.ShoulderRight] != JointTrackingState.NotTracked)
                side += Horizontal(p[(int)KinectV2Joint.ShoulderLeft] - p[(int)KinectV2Joint.ShoulderRight]);
            // Left-handed with +Y up: forward = up × (right-to-left) = (side.z, 0, -side.x).
            forward = new Vector3(side.Z, 0f, -side.X);
            // Lengths of horizontal vectors as Length() rounds them (y² = +0 adds nothing), without its dot product.
            float l = MathF.Sqrt(side.Z * side.Z + side.X * side.X);
            if (!(l > 1e-3f) || !float.IsFinite(l))
            {
                forward = Vector3.Zero;
                return false;
            }
            forward /= l;
            return true;
        }

        /// <summary>A floor plane (n, d), n·p + d = 0, from a sensor's capture space into the reference space;
        /// the zero plane (no floor found) stays zero.</summary>
        public static Vector4 TransformPlane(Vector4 plane, RigidPose pose)
        {
            if (plane == Vector4.Zero)
                return plane;
            var n = pose.TransformDirection(new Vector3(plane.X, plane.Y, plane.Z));
            return new Vector4(n, plane.W - Vector3.Dot(n, pose.Position));
        }

        /// <summary>The horizontal unit direction from <paramref name="from"/> to <paramref name="to"/>, or zero.</summary>
        public static Vector3 HorizontalDirection(Vector3 from, Vector3 to) => Horizontal(to - from);

        private static Vector3 Horizontal(Vector3 v)
        {
            v.Y = 0f;
            float l = MathF.Sqrt(v.X * v.X + v.Z * v.Z);
            return l > 1e-6f && float.IsFinite(l) ? v / l : Vector3.Zero;
        }
    }
}
