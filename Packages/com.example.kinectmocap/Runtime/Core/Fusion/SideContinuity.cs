// Whether a Kinect v2 body's left/right labels continue another pose of the same person better as reported
// or swapped: the SDK relabels a person at side-on, and neither interpolation nor fusion may blend across it.
using System.Numerics;

namespace KinectMocap
{
    internal static class SideContinuity
    {
        private static readonly KinectV2Joint[] s_pairs =
        {
            KinectV2Joint.ShoulderLeft, KinectV2Joint.ShoulderRight, KinectV2Joint.ElbowLeft, KinectV2Joint.ElbowRight,
            KinectV2Joint.WristLeft, KinectV2Joint.WristRight, KinectV2Joint.HipLeft, KinectV2Joint.HipRight,
            KinectV2Joint.KneeLeft, KinectV2Joint.KneeRight, KinectV2Joint.AnkleLeft, KinectV2Joint.AnkleRight,
        };

        /// <summary>(swapped − reported) / (swapped + reported) of the squared distances of the left/right joints
        /// of <paramref name="body"/> to <paramref name="other"/> (same space): near +1 when the labels as reported
        /// continue it, near -1 when swapped ones do, near 0 when the sides are too close together to tell. Pairs
        /// NotTracked in <paramref name="body"/> are skipped.</summary>
        public static float Evidence(Body body, Vector3[] other) => Evidence(body.Positions, body.States, other);

        /// <summary><see cref="Evidence(Body, Vector3[])"/> of a body's joint arrays, <paramref name="p"/> in
        /// <paramref name="other"/>'s space.</summary>
        public static float Evidence(Vector3[] p, JointTrackingState[] s, Vector3[] other)
        {
            // Per-axis sums, added up once at the end: four dot products per pair cost more than the rest.
            var reportedAxes = Vector3.Zero;
            var swappedAxes = Vector3.Zero;
            for (int i = 0; i < s_pairs.Length; i += 2)
            {
                int l = (int)s_pairs[i], r = (int)s_pairs[i + 1];
                if (s[l] == JointTrackingState.NotTracked || s[r] == JointTrackingState.NotTracked)
                    continue;
                Vector3 pl = p[l], pr = p[r], ol = other[l], or = other[r];
                var a = pl - ol;
                var b = pr - or;
                var c = pl - or;
                var d = pr - ol;
                reportedAxes += a * a + b * b;
                swappedAxes += c * c + d * d;
            }
            float reported = reportedAxes.X + reportedAxes.Y + reportedAxes.Z;
            float swapped = swappedAxes.X + swappedAxes.Y + swappedAxes.Z;
            float total = reported + swapped;
            return total > 1e-8f ? (swapped - reported) / total : 0f;
        }
    }
}
