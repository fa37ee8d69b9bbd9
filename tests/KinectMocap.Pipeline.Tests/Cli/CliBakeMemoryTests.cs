// Bake memory: the CLI's bake (take kept packed, decoded frame by frame, each stage's data let go before the
// next peaks) writes the same bytes as the straightforward path, and its peak memory per baked frame (glb and
// BVH), measured in a child process.
using System;
using System.Diagnostics;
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
            var start = new ProcessStartInfo(DotnetHost())
            {
                RedirectStandardOutput = true,
                RedirectStandardError = true,
                UseShellExecute = false,
            };
            foreach (string a in new[] { LocateCli(), "bake", take, "--out", output })
                start.ArgumentList.Add(a);
            using var child = Process.Start(start)!;
            var stdout = child.StandardOutput.ReadToEndAsync();
            var stderr = child.StandardError.ReadToEndAsync();
            // VmHWM only grows; the last reading before the process goes is its peak (up to the last 10 ms).
            long peak = 0;
            var watch = Stopwatch.StartNew();
            while (!child.HasExited)
            {
                peak = Math.Max(peak, ReadHighWaterMark(child.Id));
                if (watch.Elapsed > TimeSpan.FromMinutes(5))
                {
                    child.Kill();
                    Assert.Fail($"bake of a {seconds} s take ran over 5 minutes");
                }
                System.Threading.Thread.Sleep(10);
            }
            child.WaitForExit();
            Assert.That(child.ExitCode, Is.EqualTo(0), stdout.Result + stderr.Result);
            Assert.That(peak, Is.GreaterThan(0), "no VmHWM read from /proc");
            int frames = CliTakes.IntAfter(stdout.Result, format == "glb" ? "a glTF binary (" : "wrote ");
            return (frames, peak);
        }

        /// <summary>VmHWM of a process in bytes, 0 when it is gone or /proc is not there.</summary>
        private static long ReadHighWaterMark(int pid)
        {
            try
            {
                foreach (string line in File.ReadAllLines($"/proc/{pid}/status"))
                    if (line.StartsWith("VmHWM:", StringComparison.Ordinal))
                        return long.Parse(line.Substring(6).Trim().Split(' ')[0], CultureInfo.InvariantCulture) * 1024;
            }
            catch (IOException)
            {
            }
            catch (UnauthorizedAccessException)
            {
            }
            return 0;
        }

        private static string DotnetHost()
        {
            var host = Environment.GetEnvironmentVariable("DOTNET_HOST_PATH");
            return !string.IsNullOrEmpty(host) && File.Exists(host) ? host : "dotnet";
        }

        /// <summary>kinectmocap.dll in .artifacts/bin, preferring the configuration these tests were built in
        /// (the test project's ProjectReference builds it first), so it runs with its own runtimeconfig.</summary>
        private static string LocateCli()
        {
            var dir = new DirectoryInfo(AppContext.BaseDirectory);
            while (dir != null && !File.Exists(Path.Combine(dir.FullName, "KinectMocap.sln")))
                dir = dir.Parent;
            Assert.That(dir, Is.Not.Null, "the repository root (KinectMocap.sln) is not above " + AppContext.BaseDirectory);
            string bin = Path.Combine(dir!.FullName, ".artifacts", "bin", "KinectMocap.Cli");
            string configuration = new DirectoryInfo(AppContext.BaseDirectory.TrimEnd(Path.DirectorySeparatorChar)).Name;
            string preferred = Path.Combine(bin, configuration, "kinectmocap.dll");
            if (File.Exists(preferred))
                return preferred;
            var found = Directory.Exists(bin) ? Directory.GetFiles(bin, "kinectmocap.dll", SearchOption.AllDirectories) : new string[0];
            Assert.That(found, Is.Not.Empty, "build src/KinectMocap.Cli first; not found under " + bin);
            return found[0];
        }
    }
}
