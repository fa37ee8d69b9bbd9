// The weighted policy's per-joint rule (fusion.md, step 4) worked out independently in double and compared with
// SensorFusion on random joints: states, noise, outliers beyond the gate and joints only one sensor sees.
using System;
using System.Numerics;
using NUnit.Framework;

namespace KinectMocap.Tests
{
    public sealed class WeightedJointRuleTests
    {
        private static readonly KinectV2Joint[] Frame =
        {
            KinectV2Joint.SpineBase, KinectV2Joint.HipLeft, KinectV2Joint.HipRight, KinectV2Joint.ShoulderLeft, KinectV2Joint.ShoulderRight,
        };

        [TestCase(1, 0.15f, TestName = "OneSensor_EachJointIsItsOwnView")]
        [TestCase(2, 0.15f, TestName = "TwoSensors_EachJointFollowsTheDocumentedWeights")]
        [TestCase(3, 0.15f, TestName = "ThreeSensors_EachJointFollowsTheDocumentedWeights")]
        [TestCase(1, 0f, TestName = "OneSensor_InferredWeightZero_InferredJointsStillFused")]
        [TestCase(2, 0f, TestName = "TwoSensors_InferredWeightZero_OnlyInferredJointsWeighAmongThemselves")]
        [TestCase(3, 0f, TestName = "ThreeSensors_InferredWeightZero_OnlyInferredJointsWeighAmongThemselves")]
        public void EachJoint_FollowsTheDocumentedRule(int sensors, float inferredWeight)
        {
            // Sensors at different distances behind one another, all looking along +Z at a person who faces them:
            // every view weight is the front weight 1, the distance weights differ.
            var poses = new RigidPose[sensors];
            for (int k = 0; k < sensors; k++)
                poses[k] = new RigidPose(new Vector3(0f, 0f, -0.75f * k), Quaternion.Identity);
            var settings = new FusionSettings { StabilizeBoneLengths = false, InferredWeight = inferredWeight };
            var basePose = TestPoses.KinectV2TPose();
            var random = new Random(40 + sensors);
            int fused2 = 0, rejected = 0, onlyInferred = 0;
            for (int trial = 0; trial < 300; trial++)
            {
                var frames = new BodyFrame?[sensors];
                var x = new Vector3[sensors, 25];
                var state = new JointTrackingState[sensors, 25];
                var confidence = new float[sensors, 25];
                for (int k = 0; k < sensors; k++)
                {
                    var frame = new BodyFrame { SensorId = k };
                    var body = frame.AddBody();
                    body.IsTracked = true;
                    body.TrackingId = 10UL + (ulong)k;
                    for (int j = 0; j < 25; j++)
                    {
                        var reference = basePose[j];
                        var s = JointTrackingState.Tracked;
                        if (Array.IndexOf(Frame, (KinectV2Joint)j) < 0)
                        {
                            int pick = random.Next(10);
                            s = pick < 6 ? JointTrackingState.Tracked : pick < 8 ? JointTrackingState.Inferred : JointTrackingState.NotTracked;
                            // Mostly centimetres of noise; one in six a jump of up to 0.8 m.
                            float size = random.Next(6) == 0 ? 0.8f : 0.04f;
                            reference += size * new Vector3((float)random.NextDouble() - 0.5f, (float)random.NextDouble() - 0.5f, (float)random.NextDouble() - 0.5f);
                        }
                        body.Positions[j] = poses[k].InverseTransformPoint(reference);
                        body.States[j] = s;
                        body.Confidences[j] = (float)random.NextDouble();
                        // What fusion sees: the sensor's position moved into the reference space (step 1).
                        x[k, j] = poses[k].TransformPoint(body.Positions[j]);
                        state[k, j] = s;
                        confidence[k, j] = body.Confidences[j];
                    }
                    frames[k] = frame;
                }
                var fusion = new SensorFusion(poses, FusionPolicy.Weighted, settings);
                var output = new FusedFrame();
                fusion.Fuse(frames, 0, output);
                Assert.That(output.Frame.BodyCount, Is.EqualTo(1));
                var fused = output.Frame.Bodies[0];

                var distanceWeight = new double[sensors];
                for (int k = 0; k < sensors; k++)
                {
                    double d = Vector3.Distance(x[k, (int)KinectV2Joint.SpineBase], poses[k].Position);
                    distanceWeight[k] = Math.Min(4.0, Math.Max(1.0 / 16, Math.Pow(2.0 / d, 4)));
                }
                for (int j = 0; j < 25; j++)
                {
                    Expect(j, sensors, inferredWeight, x, state, confidence, distanceWeight, out var position, out double conf, out var fusedState, out uint mask, out int candidates, out bool anyRejected);
                    if (candidates >= 2)
                        fused2++;
                    if (fusedState == JointTrackingState.Inferred)
                        onlyInferred++;
                    if (anyRejected)
                        rejected++;
                    string where = $"trial {trial}, joint {(KinectV2Joint)j}";
                    Assert.That(Rotations.IsFinite(fused.Positions[j]) && float.IsFinite(fused.Confidences[j]), Is.True, where);
                    Assert.That(fused.States[j], Is.EqualTo(fusedState), where);
                    Assert.That(output.JointContributors(0, j), Is.EqualTo(mask), where);
                    Assert.That(fused.Confidences[j], Is.EqualTo(conf).Within(1e-5), where);
                    if (fusedState == JointTrackingState.NotTracked)
                        continue;
                    Assert.That(Vector3.Distance(fused.Positions[j], position), Is.LessThan(1e-5f), where);
                }
            }
            if (sensors >= 2)
            {
                Assert.That(fused2, Is.GreaterThan(1000), "joints with several candidates were exercised");
                Assert.That(rejected, Is.GreaterThan(50), "outliers beyond the gate were exercised");
            }
            Assert.That(onlyInferred, Is.GreaterThan(100), "joints only Inferred candidates see were exercised");
        }

        /// <summary>fusion.md step 4 with every view weight 1: weight = state × distance × agreement, where the state
        /// weight is InferredWeight for an Inferred candidate beside a Tracked one and 1 otherwise.</summary>
        private static void Expect(int j, int sensors, double inferredWeight, Vector3[,] x, JointTrackingState[,] state, float[,] confidence, double[] distanceWeight,
            out Vector3 position, out double conf, out JointTrackingState fusedState, out uint mask, out int n, out bool anyRejected)
        {
            var xs = new Vector3[sensors];
            var w = new double[sensors];
            var c = new double[sensors];
            var tracked = new bool[sensors];
            var k = new int[sensors];
            n = 0;
            anyRejected = false;
            bool trackedCandidate = false;
            for (int s = 0; s < sensors; s++)
                trackedCandidate |= state[s, j] == JointTrackingState.Tracked;
            for (int s = 0; s < sensors; s++)
            {
                if (state[s, j] == JointTrackingState.NotTracked)
                    continue;
                xs[n] = x[s, j];
                tracked[n] = state[s, j] == JointTrackingState.Tracked;
                w[n] = (tracked[n] || !trackedCandidate ? 1.0 : inferredWeight) * distanceWeight[s];
                c[n] = Math.Min(1.0, confidence[s, j]);
                k[n] = s;
                n++;
            }
            position = Vector3.Zero;
            conf = 0;
            mask = 0;
            fusedState = JointTrackingState.NotTracked;
            if (n == 0)
                return;
            if (n > 1)
            {
                var m = new Vector3(Median(xs, w, n, 0), Median(xs, w, n, 1), Median(xs, w, n, 2));
                int heaviest = 0;
                for (int i = 1; i < n; i++)
                    if (w[i] > w[heaviest])
                        heaviest = i;
                double keep = w[heaviest], keepConfidence = c[heaviest];
                bool anyKept = false;
                for (int i = 0; i < n; i++)
                {
                    double r = Vector3.Distance(xs[i], m);
                    double a = r > 0.3 ? 0 : 1 / (1 + (r / 0.05) * (r / 0.05));
                    anyKept |= r <= 0.3 && w[i] > 0;
                    anyRejected |= r > 0.3;
                    w[i] *= a;
                    c[i] *= a;
                }
                if (!anyKept)
                {
                    w[heaviest] = keep;
                    c[heaviest] = 0.25 * keepConfidence;
                }
            }
            double sx = 0, sy = 0, sz = 0, total = 0, miss = 1;
            bool anyTracked = false;
            for (int i = 0; i < n; i++)
            {
                if (!(w[i] > 0))
                    continue;
                sx += w[i] * xs[i].X;
                sy += w[i] * xs[i].Y;
                sz += w[i] * xs[i].Z;
                total += w[i];
                miss *= 1 - c[i];
                anyTracked |= tracked[i];
                mask |= 1u << k[i];
            }
            position = new Vector3((float)(sx / total), (float)(sy / total), (float)(sz / total));
            conf = 1 - miss;
            fusedState = anyTracked ? JointTrackingState.Tracked : JointTrackingState.Inferred;
        }

        /// <summary>Weighted median of one axis: the value where the cumulative weight passes half, halfway between
        /// two values when it lands exactly on half.</summary>
        private static float Median(Vector3[] xs, double[] w, int n, int axis)
        {
            var order = new int[n];
            for (int i = 0; i < n; i++)
                order[i] = i;
            float Value(int i) => axis == 0 ? xs[i].X : axis == 1 ? xs[i].Y : xs[i].Z;
            Array.Sort(order, (a, b) => Value(a).CompareTo(Value(b)));
            double total = 0;
            for (int i = 0; i < n; i++)
                total += w[i];
            double cumulative = 0;
            for (int i = 0; i < n; i++)
            {
                cumulative += w[order[i]];
                if (cumulative > 0.5 * total * (1 + 1e-6))
                    return Value(order[i]);
                if (cumulative >= 0.5 * total * (1 - 1e-6))
                    return i + 1 < n ? 0.5f * (Value(order[i]) + Value(order[i + 1])) : Value(order[i]);
            }
            return Value(order[n - 1]);
        }
    }
}
