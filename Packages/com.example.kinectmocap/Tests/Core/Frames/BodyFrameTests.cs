// Body and BodyFrame storage: copies carry every field and share no arrays, six bodies at most,
// reused slots come back cleared, and copying allocates nothing after warm-up.
using System;
using System.Numerics;
using System.Reflection;
using NUnit.Framework;

namespace KinectMocap.Tests
{
    public sealed class BodyFrameTests
    {
        private static void Fill(Body body, int seed)
        {
            body.TrackingId = 1000UL + (ulong)seed;
            body.IsTracked = true;
            body.HasOrientations = true;
            body.LeftHand = HandState.Open;
            body.RightHand = HandState.Lasso;
            body.FaceDetected = true;
            for (int j = 0; j < Body.MaxJoints; j++)
            {
                body.Positions[j] = new Vector3(seed + j, -j, 0.5f * j);
                body.States[j] = (JointTrackingState)((j + seed) % 3);
                body.Confidences[j] = (j + 1) / 64f;
                body.Orientations[j] = Quaternion.Normalize(new Quaternion(j, 1, seed, 2));
            }
        }

        private static void AssertSame(Body expected, Body actual, string what)
        {
            // Every public property, so a new field that CopyFrom forgets fails here.
            foreach (var property in typeof(Body).GetProperties(BindingFlags.Public | BindingFlags.Instance))
            {
                if (property.PropertyType.IsArray)
                {
                    var a = (Array)property.GetValue(expected)!;
                    var b = (Array)property.GetValue(actual)!;
                    Assert.That(b, Is.Not.SameAs(a), $"{what}: {property.Name} is shared");
                    Assert.That(b, Is.EqualTo(a), $"{what}: {property.Name}");
                }
                else
                {
                    Assert.That(property.GetValue(actual), Is.EqualTo(property.GetValue(expected)), $"{what}: {property.Name}");
                }
            }
        }

        [Test]
        public void BodyCopyFrom_CopiesEverything_IntoIndependentStorage()
        {
            var source = new Body();
            Fill(source, 3);
            var copy = new Body();
            copy.CopyFrom(source);
            AssertSame(source, copy, "copy");
            // Non-default values everywhere, so a field left at its default would have shown above.
            Assert.That(copy.TrackingId, Is.EqualTo(1003UL));
            Assert.That(copy.HasOrientations && copy.FaceDetected && copy.IsTracked, Is.True);

            source.Positions[4] = new Vector3(-9);
            source.TrackingId = 1;
            Assert.That(copy.Positions[4], Is.EqualTo(new Vector3(7, -4, 2)));
            Assert.That(copy.TrackingId, Is.EqualTo(1003UL));
        }

        [Test]
        public void BodyClear_ResetsEverything()
        {
            var body = new Body();
            Fill(body, 1);
            body.Clear();
            AssertSame(new Body(), body, "cleared");
        }

        [Test]
        public void SetJoint_UsesTheStatesDefaultConfidence()
        {
            var body = new Body();
            body.SetJoint(3, new Vector3(1, 2, 3), JointTrackingState.Inferred);
            Assert.That(body.Positions[3], Is.EqualTo(new Vector3(1, 2, 3)));
            Assert.That(body.States[3], Is.EqualTo(JointTrackingState.Inferred));
            Assert.That(body.Confidences[3], Is.EqualTo(0.5f));
            Assert.That(Body.ConfidenceOf(JointTrackingState.Tracked), Is.EqualTo(1f));
            Assert.That(Body.ConfidenceOf(JointTrackingState.NotTracked), Is.EqualTo(0f));
        }

        [Test]
        public void AddBody_GivesSixDistinctClearedBodies_ThenThrows()
        {
            var frame = new BodyFrame();
            var seen = new Body[BodyFrame.MaxBodies];
            for (int i = 0; i < BodyFrame.MaxBodies; i++)
            {
                seen[i] = frame.AddBody();
                for (int k = 0; k < i; k++)
                    Assert.That(seen[i], Is.Not.SameAs(seen[k]));
                Fill(seen[i], i);
                Assert.That(frame.BodyCount, Is.EqualTo(i + 1));
            }
            Assert.Throws<InvalidOperationException>(() => frame.AddBody());
            Assert.That(frame.BodyCount, Is.EqualTo(BodyFrame.MaxBodies));

            frame.Clear();
            Assert.That(frame.BodyCount, Is.EqualTo(0));
            var reused = frame.AddBody();
            Assert.That(reused, Is.SameAs(seen[0]), "slots are reused, not reallocated");
            AssertSame(new Body(), reused, "reused slot");
        }

        [TestCase(0)]
        [TestCase(25)]
        [TestCase(Body.MaxJoints)]
        public void AddBodyOverwritten_ClearsAllButTheJointsTheCallerWrites(int overwritten)
        {
            var frame = new BodyFrame();
            Fill(frame.AddBody(), 7);
            frame.Clear();
            // The slot held a body with every field set (Fill), so anything left uncleared shows below.
            var body = frame.AddBody(overwritten);
            Assert.That(frame.BodyCount, Is.EqualTo(1));
            // What the caller writes next: the first joints' positions, states and confidences.
            var expected = new Body();
            for (int j = 0; j < overwritten; j++)
            {
                expected.SetJoint(j, new Vector3(1, j, 2), JointTrackingState.Inferred);
                body.SetJoint(j, new Vector3(1, j, 2), JointTrackingState.Inferred);
            }
            AssertSame(expected, body, $"first {overwritten} joints written");
        }

        [Test]
        public void FrameCopyFrom_CopiesHeaderAndBodies()
        {
            var source = new BodyFrame(JointSets.AzureKinect) { SensorId = 2, Timestamp = 123_456_789L, FloorPlane = new Vector4(0, 1, 0, 0.8f) };
            for (int i = 0; i < 3; i++)
                Fill(source.AddBody(), i);
            var copy = new BodyFrame();
            for (int i = 0; i < 5; i++)
                Fill(copy.AddBody(), 50 + i);
            copy.CopyFrom(source);
            Assert.That(copy.JointSet, Is.SameAs(JointSets.AzureKinect));
            Assert.That(copy.SensorId, Is.EqualTo(2));
            Assert.That(copy.Timestamp, Is.EqualTo(123_456_789L));
            Assert.That(copy.FloorPlane, Is.EqualTo(new Vector4(0, 1, 0, 0.8f)));
            Assert.That(copy.HasFloorPlane, Is.True);
            Assert.That(copy.BodyCount, Is.EqualTo(3));
            for (int i = 0; i < 3; i++)
            {
                Assert.That(copy.Bodies[i], Is.Not.SameAs(source.Bodies[i]));
                AssertSame(source.Bodies[i], copy.Bodies[i], $"body {i}");
            }
            Assert.That(copy.FindBody(1001UL), Is.SameAs(copy.Bodies[1]));
            Assert.That(copy.FindBody(1053UL), Is.Null, "bodies past BodyCount are not found");
            Assert.That(copy.TimeInSeconds, Is.EqualTo(12.3456789).Within(1e-12));

            var clone = source.Clone();
            Assert.That(clone.BodyCount, Is.EqualTo(3));
            AssertSame(source.Bodies[2], clone.Bodies[2], "clone");
        }

        [Test]
        public void CopyFrom_AllocatesNothing_AfterWarmUp()
        {
            var source = new BodyFrame();
            for (int i = 0; i < BodyFrame.MaxBodies; i++)
                Fill(source.AddBody(), i);
            var target = new BodyFrame();
            var body = new Body();
            int next = 0;
            long bytes = AllocationMeter.Measure(() =>
            {
                target.CopyFrom(source);
                body.CopyFrom(source.Bodies[next++ % BodyFrame.MaxBodies]);
            });
            Assert.That(bytes, Is.EqualTo(0));
            Assert.That(target.BodyCount, Is.EqualTo(BodyFrame.MaxBodies));
        }
    }
}
