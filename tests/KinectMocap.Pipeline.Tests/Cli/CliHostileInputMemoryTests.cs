// The hostile inputs of issue 13 that once drove a command to gigabytes (a header rate of millions of frames a
// second, a year-long gap, a BVH frame time of a million seconds, a frame count far past the file's end), run in
// a child process: each is refused with exit 1 and its peak resident set stays far under the 400 MB bound.
using System;
using System.IO;
using NUnit.Framework;

namespace KinectMocap.Pipeline.Tests
{
    [TestFixture]
    public sealed class CliHostileInputMemoryTests
    {
        /// <summary>The bound. A refused input costs the runtime's own floor: 34-35 MB measured for each case here.</summary>
        private const long MaxPeakBytes = 400L * 1024 * 1024;
        private const long Interval = 333_333;

        [Test]
        public void CsvHeaderRateOfMillions_IsRefusedInBoundedMemory()
        {
            using var temp = new TempFolder();
            var csv = temp.File("rate.csv");
            MocapCsv.Write(CliHostileInputTests.Standing(FrameRate.Kinect30, 1_000_000, 1_000_000 + Interval, 1_000_000 + 2 * Interval), csv);
            File.WriteAllText(csv, File.ReadAllText(csv).Replace("rate=30/1", "rate=8847390/1"));
            AssertRefusedInBoundedMemory("bake", csv, "--out", temp.File("x.glb"));
        }

        [Test]
        public void CsvGapOfAYear_IsRefusedInBoundedMemory()
        {
            using var temp = new TempFolder();
            var csv = temp.File("gap.csv");
            MocapCsv.Write(CliHostileInputTests.Standing(FrameRate.Kinect30, 1_000_000, 1_000_000 + Interval, 1_000_000 + 365L * 86_400 * 10_000_000), csv);
            AssertRefusedInBoundedMemory("bake", csv, "--out", temp.File("x.glb"));
        }

        [Test]
        public void TakeGapOf1e15Ticks_IsRefusedInBoundedMemory()
        {
            using var temp = new TempFolder();
            var path = temp.File("gap.kmtake");
            Take.FromRecording(CliHostileInputTests.Standing(FrameRate.Kinect30, 1_000_000, 1_000_000 + Interval, 1_000_000_000_000_000L)).Write(path);
            AssertRefusedInBoundedMemory("bake", path, "--out", temp.File("x.bvh"));
        }

        [TestCase("Frames: 2\nFrame Time: 1e6")]
        [TestCase("Frames: 2000000000\nFrame Time: 0.0333333")]
        public void BvhWithHostileTiming_IsRefusedInBoundedMemory(string motionHeader)
        {
            using var temp = new TempFolder();
            var bvh = temp.File("hostile.bvh");
            File.WriteAllText(bvh, "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\nEnd Site\n{\nOFFSET 0 1 0\n}\n}\n" +
                "MOTION\n" + motionHeader + "\n0 0 0\n0 0 0\n");
            AssertRefusedInBoundedMemory("simulate", bvh, "--out", temp.File("x.kmtake"));
        }

        private static void AssertRefusedInBoundedMemory(params string[] args)
        {
            var run = ChildCli.Run(TimeSpan.FromSeconds(60), args);
            TestContext.Out.WriteLine($"{args[0]} {Path.GetFileName(args[1])}: {run}");
            Assert.That(run.ExitCode, Is.EqualTo(1), run.ToString());
            Assert.That(run.Error, Does.StartWith("kinectmocap: error: "), run.ToString());
            Assert.That(run.Error, Does.Contain(Path.GetFileName(args[1])), run.ToString());
            Assert.That(run.Error, Does.Not.Contain("   at "), run.ToString());
            Assert.That(run.PeakBytes, Is.LessThan(MaxPeakBytes), run.ToString());
        }
    }
}
