// Azure Kinect -> Kinect v2 joint semantics: the table by name, the hierarchy it preserves, the
// segments it keeps on a realistic skeleton, the per-body copy and the confidence levels.
using System;
using System.Numerics;
using NUnit.Framework;

namespace KinectMocap.Tests
{
    public sealed class AzureKinectMappingTests
    {
        // Written out independently of the implementation: Kinect v2 joint -> Azure joint.
        private static readonly (KinectV2Joint Kinect, AzureKinectJoint Azure)[] s_expected =
        {
            (KinectV2Joint.SpineBase, AzureKinectJoint.Pelvis),
            (KinectV2Joint.SpineMid, AzureKinectJoint.SpineNavel),
            (KinectV2Joint.SpineShoulder, AzureKinectJoint.SpineChest),
            (KinectV2Joint.Neck, AzureKinectJoint.Neck),
            (KinectV2Joint.Head, AzureKinectJoint.Head),
            (KinectV2Joint.ShoulderLeft, AzureKinectJoint.ShoulderLeft),
            (KinectV2Joint.ElbowLeft, AzureKinectJoint.ElbowLeft),
            (KinectV2Joint.WristLeft, AzureKinectJoint.WristLeft),
            (KinectV2Joint.HandLeft, AzureKinectJoint.HandLeft),
            (KinectV2Joint.HandTipLeft, AzureKinectJoint.HandTipLeft),
            (KinectV2Joint.ThumbLeft, AzureKinectJoint.ThumbLeft),
            (KinectV2Joint.ShoulderRight, AzureKinectJoint.ShoulderRight),
            (KinectV2Joint.ElbowRight, AzureKinectJoint.ElbowRight),
            (KinectV2Joint.WristRight, AzureKinectJoint.WristRight),
            (KinectV2Joint.HandRight, AzureKinectJoint.HandRight),
            (KinectV2Joint.HandTipRight, AzureKinectJoint.HandTipRight),
            (KinectV2Joint.ThumbRight, AzureKinectJoint.ThumbRight),
            (KinectV2Joint.HipLeft, AzureKinectJoint.HipLeft),
            (KinectV2Joint.KneeLeft, AzureKinectJoint.KneeLeft),
            (KinectV2Joint.AnkleLeft, AzureKinectJoint.AnkleLeft),
            (KinectV2Joint.FootLeft, AzureKinectJoint.FootLeft),
            (KinectV2Joint.HipRight, AzureKinectJoint.HipRight),
            (KinectV2Joint.KneeRight, AzureKinectJoint.KneeRight),
            (KinectV2Joint.AnkleRight, AzureKinectJoint.AnkleRight),
            (KinectV2Joint.FootRight, AzureKinectJoint.FootRight),
        };

        [Test]
        public void AFrame_IsMappedWithItsTimeFloorSensorAndEveryBody_IntoAFrameReused()
        {
            var azure = new BodyFrame(JointSets.AzureKinect) { Timestamp = 123_456, SensorId = 3, FloorPlane = new Vector4(0f, 1f, 0f, 0.8f) };
            for (int b = 0; b < 2; b++)
            {
                var body = azure.AddBody();
                body.TrackingId = (ulong)(10 + b);
                body.IsTracked = true;
                body.SetJoint((int)AzureKinectJoint.WristLeft, new Vector3(0.1f * (b + 1), 1f, 2f), JointTrackingState.Tracked);
            }
            var kinect = new BodyFrame(JointSets.KinectV2);
            kinect.AddBody();
            kinect.AddBody();
            kinect.AddBody();
            AzureKinectMapping.ToKinectV2(azure, kinect);
            Assert.That(kinect.JointSet, Is.EqualTo(JointSets.KinectV2));
            Assert.That(kinect.Timestamp, Is.EqualTo(123_456));
            Assert.That(kinect.SensorId, Is.EqualTo(3));
            Assert.That(kinect.FloorPlane, Is.EqualTo(new Vector4(0f, 1f, 0f, 0.8f)));
            Assert.That(kinect.BodyCount, Is.EqualTo(2), "the frame's earlier bodies are cleared");
            Assert.That(kinect.Bodies[1].TrackingId, Is.EqualTo(11UL));
            Assert.That(kinect.Bodies[1].Positions[(int)KinectV2Joint.WristLeft], Is.EqualTo(new Vector3(0.2f, 1f, 2f)));
            Assert.Throws<ArgumentException>(() => AzureKinectMapping.ToKinectV2(azure, azure));
        }

        [Test]
        public void Table_CoversEveryKinectJoint_AsWrittenOut()
        {
            Assert.That(s_expected.Length, Is.EqualTo(25));
            var covered = new bool[25];
            foreach (var (kinect, azure) in s_expected)
            {
                Assert.That(AzureKinectMapping.SourceOf(kinect), Is.EqualTo(azure), kinect.ToString());
                covered[(int)kinect] = true;
            }
            Assert.That(Array.TrueForAll(covered, c => c), Is.True);
        }

        [Test]
        public void NamesInBothSets_MapToThemselves_AndNoAzureJointIsUsedTwice()
        {
            var used = new bool[32];
            for (int k = 0; k < 25; k++)
            {
                var source = AzureKinectMapping.SourceOf((KinectV2Joint)k);
                Assert.That(used[(int)source], Is.False, $"{source} used twice");
                used[(int)source] = true;
                int sameName = JointSets.AzureKinect.IndexOf(JointSets.KinectV2.GetName(k));
                if (sameName >= 0)
                    Assert.That((int)source, Is.EqualTo(sameName), ((KinectV2Joint)k).ToString());
            }
        }

        [Test]
        public void EveryKinectParent_MapsToAnAzureAncestorOfTheChildsSource()
        {
            var kinect = JointSets.KinectV2;
            var azure = JointSets.AzureKinect;
            for (int k = 0; k < 25; k++)
            {
                int parent = kinect.GetParent(k);
                if (parent < 0)
                {
                    Assert.That(azure.GetParent((int)AzureKinectMapping.SourceOf((KinectV2Joint)k)), Is.EqualTo(-1));
                    continue;
                }
                int ancestor = (int)AzureKinectMapping.SourceOf((KinectV2Joint)parent);
                int a = azure.GetParent((int)AzureKinectMapping.SourceOf((KinectV2Joint)k));
                while (a >= 0 && a != ancestor)
                    a = azure.GetParent(a);
                Assert.That(a, Is.EqualTo(ancestor), $"{(KinectV2Joint)parent} -> {(KinectV2Joint)k}");
            }
        }

        [Test]
        public void RealisticSkeleton_KeepsEveryKinectSegment_AndTheSpinePointingUp()
        {
            var azure = StandingAzureBody();
            var kinect = new Body();
            AzureKinectMapping.ToKinectV2(azure, kinect);
            var set = JointSets.KinectV2;
            for (int k = 0; k < 25; k++)
            {
                int p = set.GetParent(k);
                if (p >= 0)
                    Assert.That((kinect.Positions[k] - kinect.Positions[p]).Length(), Is.GreaterThan(0.02f), $"{set.GetName(p)} -> {set.GetName(k)}");
            }
            foreach (var (from, to) in new[]
            {
                (KinectV2Joint.SpineBase, KinectV2Joint.SpineMid), (KinectV2Joint.SpineMid, KinectV2Joint.SpineShoulder),
                (KinectV2Joint.SpineShoulder, KinectV2Joint.Neck), (KinectV2Joint.Neck, KinectV2Joint.Head),
            })
            {
                var d = Vector3.Normalize(kinect.Positions[(int)to] - kinect.Positions[(int)from]);
                Assert.That(d.Y, Is.GreaterThan(0.95f), $"{from} -> {to}");
            }
            // The shoulder line still runs from the person's right (-X, facing the sensor) to their left.
            var shoulders = kinect.Positions[(int)KinectV2Joint.ShoulderLeft] - kinect.Positions[(int)KinectV2Joint.ShoulderRight];
            Assert.That(Vector3.Normalize(shoulders).X, Is.GreaterThan(0.99f));
        }

        [Test]
        public void ToKinectV2_CopiesPositionsStatesConfidences_AndBodyFlags()
        {
            var azure = new Body();
            for (int a = 0; a < 32; a++)
            {
                azure.Positions[a] = new Vector3(a, 2 * a + 0.5f, -a);
                azure.States[a] = (JointTrackingState)(a % 3);
                azure.Confidences[a] = a / 40f;
                azure.Orientations[a] = new Quaternion(0, 0, 0.6f, 0.8f);
            }
            azure.TrackingId = 77;
            azure.IsTracked = true;
            azure.HasOrientations = true;
            azure.LeftHand = HandState.Closed;
            azure.RightHand = HandState.Lasso;
            azure.FaceDetected = true;

            var kinect = new Body();
            for (int j = 0; j < 32; j++)
            {
                kinect.Positions[j] = new Vector3(99);
                kinect.States[j] = JointTrackingState.Tracked;
                kinect.Confidences[j] = 1;
                kinect.Orientations[j] = Quaternion.Identity;
            }
            AzureKinectMapping.ToKinectV2(azure, kinect);

            foreach (var (k, a) in s_expected)
            {
                Assert.That(kinect.Positions[(int)k], Is.EqualTo(azure.Positions[(int)a]), k.ToString());
                Assert.That(kinect.States[(int)k], Is.EqualTo(azure.States[(int)a]), k.ToString());
                Assert.That(kinect.Confidences[(int)k], Is.EqualTo(azure.Confidences[(int)a]), k.ToString());
            }
            // The seven joints Kinect v2 lacks ride in slots 25..31.
            var extras = new[]
            {
                AzureKinectJoint.ClavicleLeft, AzureKinectJoint.ClavicleRight, AzureKinectJoint.Nose, AzureKinectJoint.EyeLeft,
                AzureKinectJoint.EarLeft, AzureKinectJoint.EyeRight, AzureKinectJoint.EarRight,
            };
            for (int j = 25; j < 32; j++)
            {
                int a = (int)extras[j - 25];
                Assert.That(kinect.Positions[j], Is.EqualTo(azure.Positions[a]), $"slot {j}");
                Assert.That(kinect.States[j], Is.EqualTo(azure.States[a]), $"slot {j}");
                Assert.That(kinect.Confidences[j], Is.EqualTo(azure.Confidences[a]), $"slot {j}");
            }
            var back = new Body();
            AzureKinectMapping.FromKinectV2WithExtras(kinect, back);
            for (int a = 0; a < 32; a++)
            {
                Assert.That(back.Positions[a], Is.EqualTo(azure.Positions[a]), $"round trip, Azure joint {(AzureKinectJoint)a}");
                Assert.That(back.States[a], Is.EqualTo(azure.States[a]), $"round trip, Azure joint {(AzureKinectJoint)a}");
            }
            for (int j = 0; j < 32; j++)
                Assert.That(kinect.Orientations[j], Is.EqualTo(default(Quaternion)), "Azure joint frames are not Kinect v2's");
            Assert.That(kinect.HasOrientations, Is.False);
            Assert.That(kinect.TrackingId, Is.EqualTo(77UL));
            Assert.That(kinect.IsTracked, Is.True);
            Assert.That(kinect.LeftHand, Is.EqualTo(HandState.Closed));
            Assert.That(kinect.RightHand, Is.EqualTo(HandState.Lasso));
            Assert.That(kinect.FaceDetected, Is.True);
        }

        [Test]
        public void ToKinectV2_AllocatesNothing_AfterWarmUp()
        {
            var azure = StandingAzureBody();
            var kinect = new Body();
            Assert.That(AllocationMeter.Measure(() => AzureKinectMapping.ToKinectV2(azure, kinect)), Is.EqualTo(0));
            Assert.That(kinect.Positions[(int)KinectV2Joint.Head], Is.EqualTo(azure.Positions[(int)AzureKinectJoint.Head]));
        }

        [Test]
        public void ToKinectV2_InPlace_Throws()
        {
            var body = StandingAzureBody();
            Assert.Throws<ArgumentException>(() => AzureKinectMapping.ToKinectV2(body, body));
        }

        [TestCase(0, JointTrackingState.NotTracked)]
        [TestCase(1, JointTrackingState.Inferred)]
        [TestCase(2, JointTrackingState.Tracked)]
        [TestCase(3, JointTrackingState.Tracked)]
        public void FromAzureConfidence_FollowsTheDocumentedLevels(int level, JointTrackingState expected)
        {
            Assert.That(AzureKinectMapping.FromAzureConfidence(level), Is.EqualTo(expected));
        }

        [TestCase(-1)]
        [TestCase(4)]
        [TestCase(int.MaxValue)]
        public void FromAzureConfidence_OutOfRange_Throws(int level)
        {
            Assert.Throws<ArgumentOutOfRangeException>(() => AzureKinectMapping.FromAzureConfidence(level));
        }

        [Test]
        public void SourceOf_NotAKinectJoint_Throws()
        {
            Assert.Throws<ArgumentOutOfRangeException>(() => AzureKinectMapping.SourceOf((KinectV2Joint)25));
            Assert.Throws<ArgumentOutOfRangeException>(() => AzureKinectMapping.SourceOf((KinectV2Joint)(-1)));
        }

        /// <summary>An adult standing in a T-pose 2.5 m in front of the sensor, facing it, in capture
        /// space (metres, +Y up): the person's left is +X, their right -X.</summary>
        internal static Body StandingAzureBody()
        {
            var body = new Body { TrackingId = 5, IsTracked = true };
            void J(AzureKinectJoint j, float x, float y, float z) =>
                body.SetJoint((int)j, new Vector3(x, y, 2.5f + z), JointTrackingState.Tracked);
            J(AzureKinectJoint.Pelvis, 0, 0.95f, 0);
            J(AzureKinectJoint.SpineNavel, 0, 1.12f, 0.01f);
            J(AzureKinectJoint.SpineChest, 0, 1.30f, 0.01f);
            J(AzureKinectJoint.Neck, 0, 1.50f, 0.02f);
            J(AzureKinectJoint.Head, 0, 1.65f, 0);
            J(AzureKinectJoint.Nose, 0, 1.65f, -0.10f);
            for (int side = 0; side < 2; side++)
            {
                float s = side == 0 ? 1 : -1; // left at +X
                bool left = side == 0;
                J(left ? AzureKinectJoint.ClavicleLeft : AzureKinectJoint.ClavicleRight, 0.04f * s, 1.42f, 0.01f);
                J(left ? AzureKinectJoint.ShoulderLeft : AzureKinectJoint.ShoulderRight, 0.18f * s, 1.42f, 0.02f);
                J(left ? AzureKinectJoint.ElbowLeft : AzureKinectJoint.ElbowRight, 0.46f * s, 1.42f, 0.02f);
                J(left ? AzureKinectJoint.WristLeft : AzureKinectJoint.WristRight, 0.72f * s, 1.42f, 0.02f);
                J(left ? AzureKinectJoint.HandLeft : AzureKinectJoint.HandRight, 0.80f * s, 1.42f, 0.02f);
                J(left ? AzureKinectJoint.HandTipLeft : AzureKinectJoint.HandTipRight, 0.88f * s, 1.42f, 0.02f);
                J(left ? AzureKinectJoint.ThumbLeft : AzureKinectJoint.ThumbRight, 0.78f * s, 1.42f, -0.04f);
                J(left ? AzureKinectJoint.HipLeft : AzureKinectJoint.HipRight, 0.09f * s, 0.93f, 0);
                J(left ? AzureKinectJoint.KneeLeft : AzureKinectJoint.KneeRight, 0.10f * s, 0.50f, -0.01f);
                J(left ? AzureKinectJoint.AnkleLeft : AzureKinectJoint.AnkleRight, 0.10f * s, 0.08f, 0.02f);
                J(left ? AzureKinectJoint.FootLeft : AzureKinectJoint.FootRight, 0.11f * s, 0.03f, -0.12f);
                J(left ? AzureKinectJoint.EyeLeft : AzureKinectJoint.EyeRight, 0.03f * s, 1.68f, -0.08f);
                J(left ? AzureKinectJoint.EarLeft : AzureKinectJoint.EarRight, 0.07f * s, 1.66f, 0);
            }
            return body;
        }
    }
}
