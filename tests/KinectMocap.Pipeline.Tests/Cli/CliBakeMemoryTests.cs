// Bake memory: the CLI's bake (take kept packed, decoded frame by frame, each stage's data let go before the
// next peaks) writes the same bytes as the straightforward path, and its peak memory per baked frame (glb and
// BVH), measured in a child process.
using System;
using System.Globalization;
using System.IO;
using KinectMocap.Cli;
using NUnit.Framework;

namespace KinectMocap.Pipeline.Tests
{
    [TestFixture]
    public sealed class CliBakeMemoryTests
    {
        /// <summary>Peak resident bytes per baked frame, the growth from a 2- to a 10-minute take: measured
        /// about 1.5 KB for glb and for BVH with the Debug CLI (which CI runs) and 1.3-1.6 KB with the Release
        /// one, where it was 2.4-2.6 KB before the take was kept packed and 12.2 KB before the bake-memory work
        /// (performance.md, "Bake memory"). Holding the take as frame objects again (1.4 KB a frame), the
        /// solver's world rotations through the solve (0.6 KB) or SharpGLTF's own buffer merge goes over it.</summary>
        private const double MaxBytesPerFrame = 2_000;

        /// <summary>The CLI's bake (take packed, frames decoded into the pick, consumed as it goes) against the
        /// straightforward path (the take read whole as frames, ClipBaker.Solve, then Reduce or ToBvh), byte for
        /// byte, with the options that take other paths through the solve.</summary>
        [TestCase("glb", "")]
        [TestCase("bvh", "")]
        [TestCase("glb", "--foot-lock")]
        [TestCase("bvh", "--filter kinect-sdk")]
        [TestCase("bvh", "--mirror --filter none")]
        [TestCase("glb", "edits")]
        [TestCase("bvh", "edits")]
        public void Bake_writes_the_bytes_of_the_straightforward_path(string format, string options)
        {
            using var dir = new TempFolder();
            string take = dir.File("walk.kmtake");
            // Default simulation drops 1 % of frames, so the resampler and its copy are on the path too.
            CliTakes.Simulate(take, "walk", "--seconds", "20", "--seed", "5");
            EditList? edits = null;
            if (options == "edits")
            {
                var trim = CliRun.Of("trim", take, "--cut-left", "20", "--cut-right", "500", "--cut-frame", "200");
                Assert.That(trim.ExitCode, Is.EqualTo(0), trim.ToString());
                edits = EditList.Load(EditList.PathFor(take));
                options = "";
            }
            string baked = dir.File("cli." + format);
            var args = new System.Collections.Generic.List<string> { "bake", take, "--out", baked };
            args.AddRange(options.Split(' ', StringSplitOptions.RemoveEmptyEntries));
            var run = CliRun.Of(args.ToArray());
            Assert.That(run.ExitCode, Is.EqualTo(0), run.ToString());

            // Today's path without any of the memory work: the take read whole, its frames copied.
            var recording = TakeReader.ReadAll(take).ToRecording(take);
            var settings = new BakeSettings
            {
                Selection = BodySelection.Closest,
                Filter = options.Contains("kinect-sdk") ? BodyFilterPreset.KinectSdk : options.Contains("none") ? BodyFilterPreset.None : BodyFilterPreset.Default,
                RotationErrorDegrees = 0.5f,
                PositionErrorMetres = 0.0005f,
                FootLock = options.Contains("--foot-lock"),
                Retarget = new RetargetOptions { VerticalMovement = true, Grounding = true, MovementMultiplier = 1f, Mirror = options.Contains("--mirror") },
            };
            var solved = ClipBaker.Solve(recording, Mannequin.Create(1.75f), settings, edits);
            Assert.That(solved.DroppedFrames, Is.GreaterThan(0), "the take should exercise resampling");
            string reference = dir.File("reference." + format);
            if (format == "glb")
                Gltf.GltfClipExporter.Export(ClipBaker.Reduce(solved, settings), reference);
            else
                BvhWriter.Write(OfflineBaker.ToBvh(solved), reference);

            var expected = File.ReadAllBytes(reference);
            var actual = File.ReadAllBytes(baked);
            Assert.That(actual.Length, Is.EqualTo(expected.Length), "file length");
            Assert.That(actual, Is.EqualTo(expected), "the CLI's bake differs from the straightforward path");
        }

        /// <summary>Bakes a 2- and a 10-minute take in a child process and reports the peak resident set
        /// (VmHWM) of each and the growth per baked frame between them (the floor cancels out).</summary>
        [TestCase("glb")]
        [TestCase("bvh")]
        public void Bake_peak_memory_per_frame_is_bounded(string format)
        {
            using var dir = new TempFolder();
            var shortRun = PeakOfBake(dir, 120, format);
            var longRun = PeakOfBake(dir, 600, format);
            double perFrame = (double)(longRun.PeakBytes - shortRun.PeakBytes) / (longRun.Frames - shortRun.Frames);
            double floor = shortRun.PeakBytes - perFrame * shortRun.Frames;
            TestContext.Out.WriteLine(string.Format(CultureInfo.InvariantCulture,
                "bake to {0}: {1} frames peak {2:0.0} MB, {3} frames peak {4:0.0} MB: {5:0} bytes per frame above a floor of {6:0.0} MB",
                format, shortRun.Frames, shortRun.PeakBytes / 1048576.0, longRun.Frames, longRun.PeakBytes / 1048576.0, perFrame, floor / 1048576.0));
            Assert.That(perFrame, Is.LessThan(MaxBytesPerFrame), "peak bytes per baked frame");
        }

        private static (int Frames, long PeakBytes) PeakOfBake(TempFolder dir, int seconds, string format)
        {
            string take = dir.File($"walk{seconds}.kmtake");
            CliTakes.Simulate(take, "walk", "--seconds", seconds.ToString(CultureInfo.InvariantCulture), "--seed", "3");
            string output = dir.File($"walk{seconds}.{format}");
            var run = ChildCli.Run(TimeSpan.FromMinutes(5), "bake", take, "--out", output);
            Assert.That(run.ExitCode, Is.EqualTo(0), run.ToString());
            int frames = CliTakes.IntAfter(run.Output, format == "glb" ? "a glTF binary (" : "wrote ");
            return (frames, run.PeakBytes);
        }
    }
}
