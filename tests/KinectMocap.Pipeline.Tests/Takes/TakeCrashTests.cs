// Kills a process that is writing a take at 100 random moments; every file it leaves must read back,
// without an exception, as an exact prefix of what it was writing, damaged at most in its last record.
using System;
using System.Diagnostics;
using System.IO;
using System.Threading;
using KinectMocap.TakeCrashChild;
using NUnit.Framework;

namespace KinectMocap.Pipeline.Tests.Takes
{
    public sealed class TakeCrashTests
    {
        private const int Kills = 100;

        [Test, Timeout(180_000)]
        public void KilledWriter_LeavesAReadablePrefix()
        {
            string child = ChildCli.LocateBuilt("KinectMocap.TakeCrashChild", "KinectMocap.TakeCrashChild.dll", "tests/KinectMocap.TakeCrashChild");
            string dir = Path.Combine(Path.GetTempPath(), "kinectmocap-crash-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(dir);
            var random = new Random(4242);
            var expected = new BodyFrame(JointSets.KinectV2);
            long totalFrames = 0, minFrames = long.MaxValue, maxFrames = 0;
            int tornRecords = 0;
            var clock = Stopwatch.StartNew();
            try
            {
                for (int run = 0; run < Kills; run++)
                {
                    string path = Path.Combine(dir, run + ".take");
                    bool quantize = run % 2 == 0;
                    var start = new ProcessStartInfo(ChildCli.DotnetHost())
                    {
                        RedirectStandardOutput = true,
                        UseShellExecute = false,
                    };
                    start.ArgumentList.Add(child);
                    start.ArgumentList.Add(path);
                    start.ArgumentList.Add(quantize ? "1" : "0");
                    using (var process = Process.Start(start)!)
                    {
                        Assert.That(process.StandardOutput.ReadLine(), Is.EqualTo("started"), "run " + run + ": the child did not start");
                        // Mostly within the first frames, sometimes well into the take.
                        int wait = random.Next(4) == 0 ? random.Next(40, 120) : random.Next(0, 15);
                        if (wait > 0)
                            Thread.Sleep(wait);
                        else
                            Thread.SpinWait(random.Next(1, 20000));
                        process.Kill();
                        process.WaitForExit();
                    }

                    long length = new FileInfo(path).Length;
                    var take = TakeReader.ReadAll(path);
                    var report = take.Report!;
                    string at = $"run {run} ({length} bytes): {report}";
                    Assert.That(report.HasEndRecord, Is.False, at);
                    Assert.That(report.Skips.Count, Is.LessThanOrEqualTo(1), at);
                    if (report.Skips.Count == 1)
                    {
                        tornRecords++;
                        Assert.That(report.Skips[0].Reason, Is.EqualTo(TakeSkipReason.TruncatedRecord), at);
                        Assert.That(report.Skips[0].Offset + report.Skips[0].Length, Is.EqualTo(length), at);
                    }
                    for (int i = 0; i < take.Frames.Count; i++)
                    {
                        CrashTakeSequence.Fill(expected, i);
                        string? problem = Compare(expected, take.Frames[i]);
                        if (problem != null)
                            Assert.Fail($"{at}: frame {i}: {problem}");
                    }
                    using (var reader = new TakeReader(path))
                        Assert.That(reader.FrameCount, Is.EqualTo(take.Frames.Count), at);
                    totalFrames += take.Frames.Count;
                    minFrames = Math.Min(minFrames, take.Frames.Count);
                    maxFrames = Math.Max(maxFrames, take.Frames.Count);
                    File.Delete(path);
                }
            }
            finally
            {
                Directory.Delete(dir, true);
            }
            TestContext.WriteLine($"{Kills} kills in {clock.Elapsed.TotalSeconds:F1} s: {minFrames}..{maxFrames} frames survived " +
                $"(mean {totalFrames / Kills}), {tornRecords} kills tore a record");
        }

        /// <summary>Null when the frames agree: exact except positions, which may be quantised (0.25 mm).</summary>
        private static string? Compare(BodyFrame expected, BodyFrame actual)
        {
            if (actual.Timestamp != expected.Timestamp)
                return $"timestamp {actual.Timestamp}, expected {expected.Timestamp}";
            if (actual.FloorPlane != expected.FloorPlane || actual.BodyCount != expected.BodyCount)
                return "floor plane or body count differ";
            for (int b = 0; b < expected.BodyCount; b++)
            {
                var e = expected.Bodies[b];
                var a = actual.Bodies[b];
                if (a.TrackingId != e.TrackingId || a.IsTracked != e.IsTracked || a.LeftHand != e.LeftHand)
                    return $"body {b}: id, tracked flag or hand state differ";
                for (int j = 0; j < 25; j++)
                {
                    if (a.States[j] != e.States[j] || a.Confidences[j] != e.Confidences[j])
                        return $"body {b} joint {j}: state or confidence differ";
                    if ((a.Positions[j] - e.Positions[j]).Length() > 0.00025f * 1.7321f + 1e-6f)
                        return $"body {b} joint {j}: position {a.Positions[j]}, expected {e.Positions[j]}";
                }
            }
            return null;
        }
    }
}
