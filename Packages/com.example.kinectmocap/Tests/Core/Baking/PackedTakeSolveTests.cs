// A take kept packed (its file's bytes, decoded frame by frame into the pick) reads the frames ReadAll
// reads and solves to the poses Solve gives on them, bit for bit: Kinect v2 and Azure Kinect, with dropped
// frames (resampled), edits (trims and a cut frame), mirroring and without the default filter.
using System;
using NUnit.Framework;

namespace KinectMocap.Tests
{
    public sealed class PackedTakeSolveTests
    {
        [Test]
        public void Frames_AreReadAllsFrames_WithTheSameReport()
        {
            var frames = TakeSamples.RandomFrames(JointSets.KinectV2, 60, seed: 4);
            var bytes = TakeSamples.Write(TakeSamples.Header(JointSets.KinectV2), frames, quantize: true);
            // A frame record appended again after the end: ReadAll drops it as out of order, so must the pack.
            var damaged = new byte[bytes.Length + 40];
            Array.Copy(bytes, damaged, bytes.Length);
            Array.Copy(bytes, 700, damaged, bytes.Length, 40);
            foreach (var data in new[] { bytes, damaged })
            {
                var all = TakeReader.ReadAll(data, "take");
                var packed = PackedTake.Read(data, "take");
                Assert.That(packed.FrameCount, Is.EqualTo(all.Frames.Count));
                Assert.That(packed.Report.ToString(), Is.EqualTo(all.Report!.ToString()));
                var frame = new BodyFrame();
                for (int i = 0; i < all.Frames.Count; i++)
                {
                    packed.ReadFrame(i, frame);
                    Assert.That(packed.Timestamp(i), Is.EqualTo(all.Frames[i].Timestamp));
                    TakeSamples.AssertSame(all.Frames[i], frame, quantized: false, $"frame {i}");
                }
            }
        }

        [TestCase(false, BodyFilterPreset.Default, false, false)]
        [TestCase(false, BodyFilterPreset.Default, true, true)]
        [TestCase(false, BodyFilterPreset.KinectSdk, false, true)]
        [TestCase(true, BodyFilterPreset.Default, true, false)]
        [TestCase(true, BodyFilterPreset.None, false, false)]
        public void SolveConsuming_SolvesThePosesOfSolve(bool azure, BodyFilterPreset filter, bool withEdits, bool mirror)
        {
            var performer = TestAvatars.Build(TestAvatars.Proportions.Scaled(1.02f), seed: 3);
            var take = SmoothTake.Make(performer, 200, seed: 6, noise: 0.01f);
            foreach (int i in new[] { 150, 90, 89, 30 })
                take.Frames.RemoveAt(i);
            var jointSet = azure ? JointSets.AzureKinect : JointSets.KinectV2;
            var frames = new BodyFrame[take.Frames.Count];
            for (int i = 0; i < frames.Length; i++)
            {
                frames[i] = new BodyFrame(jointSet, 1) { Timestamp = take.Frames[i].Timestamp, FloorPlane = take.Frames[i].FloorPlane };
                var body = frames[i].AddBody();
                if (azure)
                    AzureKinectMapping.FromKinectV2WithExtras(take.Frames[i].Bodies[0], body);
                else
                    body.CopyFrom(take.Frames[i].Bodies[0]);
            }
            var header = new TakeHeader(jointSet, take.NominalRate);
            var bytes = TakeSamples.Write(header, frames, quantize: true);
            EditList? edits = null;
            if (withEdits)
            {
                edits = new EditList();
                edits.Add(EditOperation.CutLeft(5));
                edits.Add(EditOperation.CutRight(180));
                edits.Add(EditOperation.CutFrame(60));
            }
            var settings = new BakeSettings { Filter = filter };
            settings.Retarget.Mirror = mirror;

            var expected = ClipBaker.Solve(TakeReader.ReadAll(bytes, "take").ToRecording("take"), Mannequin.Create(), settings, edits);
            var packed = PackedTake.Read(bytes, "take");
            var actual = ClipBaker.SolveConsuming(packed, Mannequin.Create(), settings, edits);

            Assert.That(expected.DroppedFrames, Is.GreaterThan(0), "the resampler runs");
            Assert.That(actual.InputFrames, Is.EqualTo(expected.InputFrames));
            Assert.That(actual.DroppedFrames, Is.EqualTo(expected.DroppedFrames));
            Assert.That(actual.FramesWithoutBody, Is.EqualTo(expected.FramesWithoutBody));
            Assert.That(actual.Times, Is.EqualTo(expected.Times));
            var a = new HumanoidPose();
            for (int i = 0; i < expected.FrameCount; i++)
            {
                actual.GetPose(i, a);
                Assert.That(PoseStoreTests.Differs(expected.Poses[i], a), Is.Null, $"frame {i}");
            }
            Assert.That(() => packed.ReadFrame(0, new BodyFrame()), Throws.InvalidOperationException, "the bytes are released after the pick");
        }
    }
}
