// `calibrate` then `fuse --rig rig.json --clock auto` with B's clock unknown: fuse estimates the very clock
// calibrate printed (one core routine, ClockedCalibration.ClockForPose), on a steady turn and a squat.
using System;
using System.Globalization;
using System.Text.RegularExpressions;
using KinectMocap.Cli;
using KinectMocap.Tests;
using NUnit.Framework;

namespace KinectMocap.Pipeline.Tests
{
    public sealed class CliOneClockTests
    {
        private const double BAheadMs = 500;

        /// <summary>The takes `evaluate CLIP --sensors 2 --pose -2.5,0,2.5,90 --seed 1` calibrates: A at the origin,
        /// B at 90° with its clock 0.5 s ahead, 1.5 cm white noise, written as A's and B's .kmtake.</summary>
        private static void WriteTakes(TempFolder temp, string clip, out string a, out string b)
        {
            const int seed = 1;
            const float distance = 2.5f;
            var avatar = EvaluateCommand.LoadAvatar("mannequin", out _);
            var motion = EvaluateCommand.CreateMotion(clip, avatar, "mannequin", out _, out _);
            var noise = EvaluateCommand.SensorSettings(EvaluateSensors.DefaultNoiseCentimetres, distance);
            var sensorB = new SimulatedSensor(1, FuseCommand.ParsePose("-2.5,0,2.5,90"), seed + 1)
            {
                Settings = EvaluateCommand.SensorSettings(EvaluateSensors.DefaultNoiseCentimetres, distance),
                ClockOffsetTicks = (long)(BAheadMs * 1e4),
                PhaseTicks = FrameRate.Kinect30.TicksOfFrame(1) / 2,
            };
            var rig = new RigEvaluator(motion, new EvaluationSettings { Sensor = noise, Distance = distance, Seed = seed }, new[] { sensorB });
            a = temp.File("a.kmtake");
            b = temp.File("b.kmtake");
            Take.FromRecording(rig.Runs[0].Recording).Write(a);
            Take.FromRecording(rig.Runs[1].Recording).Write(b);
        }

        private static double Ms(string output, string pattern)
        {
            var m = Regex.Match(output, pattern);
            Assert.That(m.Success, Is.True, output);
            return double.Parse(m.Groups[1].Value, CultureInfo.InvariantCulture);
        }

        [TestCase("turn")]
        [TestCase("squat")]
        public void ClockUnknown_FuseWithTheRig_EstimatesTheClockCalibratePrinted(string clip)
        {
            using var temp = new TempFolder();
            WriteTakes(temp, clip, out var a, out var b);
            string rig = temp.File("rig.json");
            var calibrateStarted = DateTime.UtcNow;
            var calibrated = CliRun.Of("calibrate", a, b, "--out", rig);
            double calibrateSeconds = (DateTime.UtcNow - calibrateStarted).TotalSeconds;
            Assert.That(calibrated.ExitCode, Is.EqualTo(0), calibrated.ToString());
            double calibrateMs = Ms(calibrated.Output, @"clock:     sensor 1 offset (-?[0-9.]+) ms");

            var started = DateTime.UtcNow;
            var fused = CliRun.Of("fuse", a, b, "--rig", rig, "--clock", "auto", "--out", temp.File("fused.kmtake"));
            double seconds = (DateTime.UtcNow - started).TotalSeconds;
            Assert.That(fused.ExitCode, Is.EqualTo(0), fused.ToString());
            Assert.That(fused.Output, Does.Contain("estimated from the motion (score"), "fuse still describes its estimate");
            double fuseMs = Ms(fused.Output, @"clock:   sensor 1 offset (-?[0-9.]+) ms");
            TestContext.WriteLine($"{clip}: calibrate {calibrateMs} ms, fuse {fuseMs} ms (calibrate took {calibrateSeconds:0.0} s, fuse {seconds:0.0} s)");
            Assert.That(fuseMs, Is.EqualTo(calibrateMs).Within(0.1), "fuse --clock auto reproduces calibrate's clock");
            Assert.That(calibrateMs, Is.EqualTo(BAheadMs).Within(10), "B minus A, near the true 500 ms");
        }
    }
}
