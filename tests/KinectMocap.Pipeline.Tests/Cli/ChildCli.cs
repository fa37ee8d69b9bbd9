// Runs the kinectmocap CLI in a child process and watches its peak resident set (VmHWM in /proc), for the
// tests that bound what a command costs in memory, which an in-process run cannot measure.
using System;
using System.Diagnostics;
using System.Globalization;
using System.IO;
using NUnit.Framework;

namespace KinectMocap.Pipeline.Tests
{
    internal sealed class ChildCli
    {
        public int ExitCode { get; private set; }
        public string Output { get; private set; } = "";
        public string Error { get; private set; } = "";
        /// <summary>The child's peak resident set, bytes (the last reading before it exited, 10 ms apart).</summary>
        public long PeakBytes { get; private set; }
        public TimeSpan Elapsed { get; private set; }

        public override string ToString() => $"exit {ExitCode}, peak {PeakBytes / 1048576.0:0.0} MB, {Elapsed.TotalSeconds:0.0} s\n{Output}{Error}";

        /// <summary>Runs <paramref name="args"/>; kills the child and fails the test past <paramref name="limit"/>.</summary>
        public static ChildCli Run(TimeSpan limit, params string[] args)
        {
            var start = new ProcessStartInfo(DotnetHost())
            {
                RedirectStandardOutput = true,
                RedirectStandardError = true,
                UseShellExecute = false,
            };
            start.ArgumentList.Add(LocateCli());
            foreach (string a in args)
                start.ArgumentList.Add(a);
            var watch = Stopwatch.StartNew();
            using var child = Process.Start(start)!;
            var stdout = child.StandardOutput.ReadToEndAsync();
            var stderr = child.StandardError.ReadToEndAsync();
            // VmHWM only grows; the last reading before the process goes is its peak (up to the last 10 ms).
            long peak = 0;
            while (!child.HasExited)
            {
                peak = Math.Max(peak, ReadHighWaterMark(child.Id));
                if (watch.Elapsed > limit)
                {
                    child.Kill();
                    Assert.Fail($"kinectmocap {string.Join(" ", args)} ran over {limit.TotalSeconds:0} s");
                }
                System.Threading.Thread.Sleep(10);
            }
            child.WaitForExit();
            Assert.That(peak, Is.GreaterThan(0), "no VmHWM read from /proc");
            return new ChildCli { ExitCode = child.ExitCode, Output = stdout.Result, Error = stderr.Result, PeakBytes = peak, Elapsed = watch.Elapsed };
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

        /// <summary>The dotnet host running these tests (DOTNET_HOST_PATH), else "dotnet" on the PATH.</summary>
        internal static string DotnetHost()
        {
            var host = Environment.GetEnvironmentVariable("DOTNET_HOST_PATH");
            return !string.IsNullOrEmpty(host) && File.Exists(host) ? host : "dotnet";
        }

        /// <summary>kinectmocap.dll in .artifacts/bin, preferring the configuration these tests were built in
        /// (the test project's ProjectReference builds it first), so it runs with its own runtimeconfig.</summary>
        private static string LocateCli() => LocateBuilt("KinectMocap.Cli", "kinectmocap.dll", "src/KinectMocap.Cli");

        /// <summary><paramref name="dll"/> of <paramref name="project"/> in .artifacts/bin, preferring the
        /// configuration these tests were built in; fails the test saying what to build when it is not there.</summary>
        internal static string LocateBuilt(string project, string dll, string projectPath)
        {
            var dir = new DirectoryInfo(AppContext.BaseDirectory);
            while (dir != null && !File.Exists(Path.Combine(dir.FullName, "KinectMocap.sln")))
                dir = dir.Parent;
            Assert.That(dir, Is.Not.Null, "the repository root (KinectMocap.sln) is not above " + AppContext.BaseDirectory);
            string bin = Path.Combine(dir!.FullName, ".artifacts", "bin", project);
            string configuration = new DirectoryInfo(AppContext.BaseDirectory.TrimEnd(Path.DirectorySeparatorChar)).Name;
            string preferred = Path.Combine(bin, configuration, dll);
            if (File.Exists(preferred))
                return preferred;
            var found = Directory.Exists(bin) ? Directory.GetFiles(bin, dll, SearchOption.AllDirectories) : new string[0];
            Assert.That(found, Is.Not.Empty, $"build {projectPath} first; not found under " + bin);
            return found[0];
        }
    }
}
