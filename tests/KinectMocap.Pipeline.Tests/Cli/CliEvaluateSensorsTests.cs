// `kinectmocap evaluate --sensors N` end to end: the table, the JSON, calibration and clock recovered with
// the clocks 0.5 s apart and unknown, fusion no worse than the better sensor, and bad input.
using System;
using System.Text.Json;
using KinectMocap.Tests;
using NUnit.Framework;

namespace KinectMocap.Pipeline.Tests
{
    public sealed class CliEvaluateSensorsTests
    {
        [Test]
        public void TwoSensors_Table_ShowsEachSensor_TheFused_TheIdeal_AndTheCalibrationAndClockErrors()
        {
            using var dir = new TempFolder();
            var run = CliRun.Of("evaluate", "turn", "--sensors", "2", "--pose", "-2.5,0,2.5,90", "--filter", "none", "--plot", dir.File("t.png"));
            Assert.That(run.ExitCode, Is.EqualTo(0), run.ToString());
            foreach (var column in new[] { "sensor A", "sensor B", "fused", "ideal" })
                Assert.That(run.Output, Does.Contain(column));
            Assert.That(run.Output, Does.Contain("clock offset 500.0 ms").And.Contain("B minus A"), "B's simulated clock, with the sign");
            Assert.That(run.Output, Does.Match(@"calibration B: error \d+\.\d\d°, \d+\.\d\d cm"));
            // The error is the estimate's distance from the true 500 ms: this turn's clock is 501.9 ms (the valley scan's
            // within calibrate's rounds, ClockedCalibration.ClockForPose), 1.9 ms late; it was 494.5 ms with one scan after them.
            var clock = System.Text.RegularExpressions.Regex.Match(run.Output, @"clock B: +error (\d+\.\d{3}) ms; estimated offset (\d+\.\d+) ms");
            Assert.That(clock.Success, Is.True, "the clock line");
            double error = double.Parse(clock.Groups[1].Value, System.Globalization.CultureInfo.InvariantCulture);
            double offset = double.Parse(clock.Groups[2].Value, System.Globalization.CultureInfo.InvariantCulture);
            Assert.That(System.Math.Abs(error), Is.LessThan(10.0), "clock error, ms");
            Assert.That(System.Math.Abs(offset - 500.0), Is.EqualTo(error).Within(0.002), "the error is the estimate's distance from the true 500 ms");
            // With the clock 1.9 ms off the fused take meets the ideal (x0.999 on 2026-12-18): within 1% of it, not clearly below.
            Assert.That(run.Output, Does.Match(@"fused limbs: x0\.\d{3} the better sensor, x(0\.99\d|1\.\d{3}) the ideal"),
                "the fused take beats the better sensor and does not clearly beat the ideal");
            Assert.That(System.IO.File.Exists(dir.File("t.png")));
        }

        [TestCase("turn", "-2.5,0,2.5,90")]
        [TestCase("squat", "-2.5,0,2.5,90")]
        [TestCase("turn", "0,0,5,180")]
        public void TwoSensors_ClocksHalfASecondApartAndUnknown_CalibrateWithin1DegreeAnd2Cm_AndFusionBeatsTheBetterSensor(string clip, string pose)
        {
            using var dir = new TempFolder();
            var root = Json(CliRun.Of("evaluate", clip, "--sensors", "2", "--pose", pose, "--clock-offset-ms", "500", "--filter", "none",
                "--json", "--plot", dir.File("p.png")));
            AssertCalibrated(root, 500);
            AssertFusionBetweenIdealAndBetterSensor(root);
        }

        /// <summary>The issue's targets with equal noise, met by the default weights (measured per view, each joint at
        /// its own distance): 0.97-1.03x the ideal and 0.54-0.74x the better sensor here (2026-12-18, seeds 1 and 2).
        /// `--weights view` is 1.12-1.37x the ideal on the same runs (it weighs an equally noisy side view at 0.6 and a
        /// back view at 0.3). The squat needs its clock within a few milliseconds (the ideal has the true clocks): 10-16 ms
        /// off it was 1.04-1.11x the ideal; with the whole-frame position refinement it is 0.3-0.9 ms off and
        /// 0.98-0.99x, at 90° as at 180°. The walk and the wave at 180°, once refused by the clock estimate and by
        /// calibration, are 0.97-0.99x the ideal and 0.64-0.70x the better sensor.</summary>
        [TestCase("turn", "-2.5,0,2.5,90")]
        [TestCase("turn", "0,0,5,180")]
        [TestCase("arm-circles", "-2.5,0,2.5,90")]
        [TestCase("arm-circles", "0,0,5,180")]
        [TestCase("squat", "-2.5,0,2.5,90")]
        [TestCase("squat", "0,0,5,180")]
        [TestCase("hop", "0,0,5,180")]
        [TestCase("kick", "-2.5,0,2.5,90")]
        [TestCase("wave", "-2.5,0,2.5,90")]
        [TestCase("wave", "0,0,5,180")]
        [TestCase("walk", "-2.5,0,2.5,90")]
        [TestCase("walk", "0,0,5,180")]
        public void DefaultWeights_EqualNoise_WithinTenPercentOfTheIdeal_AndAtMost80PercentOfTheBetterSensor(string clip, string pose)
        {
            using var dir = new TempFolder();
            foreach (var seed in new[] { "1", "2" })
            {
                var root = Json(CliRun.Of("evaluate", clip, "--sensors", "2", "--pose", pose, "--seed", seed,
                    "--filter", "none", "--json", "--plot", dir.File("m.png")));
                AssertFusionBetweenIdealAndBetterSensor(root);
                Assert.That(root.GetProperty("fusedOverIdeal").GetDouble(), Is.LessThanOrEqualTo(1.05), $"seed {seed}");
                Assert.That(root.GetProperty("fusedOverBetterSensor").GetDouble(), Is.LessThanOrEqualTo(0.8), $"seed {seed}");
            }
        }

        /// <summary>Noise x2 side-on and x3 (or x2) from behind: the default is 0.98-1.04x the ideal (the view rule
        /// 1.00-1.06x); the better sensor is no longer equally noisy, so only the ideal is a target.</summary>
        [TestCase("hop", "-2.5,0,2.5,90", "3")]
        [TestCase("squat", "-2.5,0,2.5,90", "3")]
        [TestCase("turn", "0,0,5,180", "2")]
        [TestCase("arm-circles", "0,0,5,180", "2")]
        public void DefaultWeights_ViewDependentNoise_WithinTenPercentOfTheIdeal(string clip, string pose, string back)
        {
            using var dir = new TempFolder();
            foreach (var seed in new[] { "1", "2" })
            {
                var root = Json(CliRun.Of("evaluate", clip, "--sensors", "2", "--pose", pose, "--seed", seed, "--noise-side", "2", "--noise-back", back,
                    "--filter", "none", "--json", "--plot", dir.File("v.png")));
                AssertFusionBetweenIdealAndBetterSensor(root);
                Assert.That(root.GetProperty("fusedOverIdeal").GetDouble(), Is.LessThanOrEqualTo(1.05), $"seed {seed}");
            }
        }

        /// <summary>`--weights view` still gives the view rule: on equal noise it is the farther from the ideal.</summary>
        [Test]
        public void ViewWeights_AreTheViewRule_FartherFromTheIdealWithEqualNoise()
        {
            using var dir = new TempFolder();
            var view = Json(CliRun.Of("evaluate", "arm-circles", "--sensors", "2", "--pose", "0,0,5,180", "--weights", "view",
                "--filter", "none", "--json", "--plot", dir.File("w.png")));
            var measured = Json(CliRun.Of("evaluate", "arm-circles", "--sensors", "2", "--pose", "0,0,5,180",
                "--filter", "none", "--json", "--plot", dir.File("w.png")));
            AssertFusionBetweenIdealAndBetterSensor(view);
            Assert.That(view.GetProperty("fusedOverIdeal").GetDouble(), Is.GreaterThan(1.2), "the view rule weighs the back view 0.3");
            Assert.That(measured.GetProperty("fusedOverIdeal").GetDouble(), Is.LessThan(view.GetProperty("fusedOverIdeal").GetDouble() - 0.2));
        }

        /// <summary>A drifting clock is simulated and reported; over 12 s the estimator fits no drift (it needs 2
        /// minutes) and the 1.2 ms of drift stays within the offset's error. Live bakes work on the fused take too.</summary>
        [Test]
        public void DriftingClock_Live_IsSimulatedAndStillCalibrates()
        {
            using var dir = new TempFolder();
            var root = Json(CliRun.Of("evaluate", "squat", "--sensors", "2", "--pose", "-2.5,0,2.5,90", "--clock-offset-ms", "350",
                "--clock-drift-ppm", "100", "--live", "--json", "--plot", dir.File("d.png")));
            Assert.That(root.GetProperty("live").GetBoolean());
            var clock = root.GetProperty("calibrations")[0].GetProperty("clock");
            Assert.That(clock.GetProperty("trueDriftPpm").GetDouble(), Is.EqualTo(100.0).Within(1e-6));
            AssertCalibrated(root, 350);
            AssertFusionBetweenIdealAndBetterSensor(root);
        }

        /// <summary>With the default weights the CMU walk is 0.99-1.01x the ideal here (2026-12-18).</summary>
        [Test]
        public void Cmu_At90And180Degrees_CalibratesWithClocksUnknown_AndFusionBeatsTheBetterSensor()
        {
            var bvh = SharedData.Require("bvh/cmu/131_01.bvh");
            using var dir = new TempFolder();
            foreach (var pose in new[] { "-3,0,3,90", "0,0,6,180" })
            {
                var root = Json(CliRun.Of("evaluate", bvh, "--distance", "3", "--sensors", "2", "--pose", pose, "--clock-offset-ms", "-450",
                    "--filter", "none", "--json", "--plot", dir.File("c.png")));
                AssertCalibrated(root, -450);
                AssertFusionBetweenIdealAndBetterSensor(root);
                Assert.That(root.GetProperty("fusedOverIdeal").GetDouble(), Is.LessThanOrEqualTo(1.05), pose);
                Assert.That(root.GetProperty("fusedOverBetterSensor").GetDouble(), Is.LessThanOrEqualTo(0.8), pose);
            }
        }

        /// <summary>The CMU walk with noise x2 side-on and x3 from behind, B at 90°: the fused take's labels are right,
        /// and baking it with the single-sensor turn-around correction (which follows the heading from a person who
        /// first faced the sensor) swapped them in 148 of 248 frames once the walker turned away from both sensors.</summary>
        [Test]
        public void Cmu_ViewDependentNoise_NoFlippedFrame_WithinTenPercentOfTheIdeal()
        {
            var bvh = SharedData.Require("bvh/cmu/131_01.bvh");
            using var dir = new TempFolder();
            foreach (var seed in new[] { "1", "2" })
            {
                var root = Json(CliRun.Of("evaluate", bvh, "--distance", "3", "--sensors", "2", "--pose", "-3,0,3,90", "--seed", seed,
                    "--noise-side", "2", "--noise-back", "3", "--filter", "none", "--json", "--plot", dir.File("f.png")));
                AssertFusionBetweenIdealAndBetterSensor(root);
                // 0.98 and 1.03 (the view rule 0.99 and 1.08): the walker turns away from both sensors.
                Assert.That(root.GetProperty("fusedOverIdeal").GetDouble(), Is.LessThanOrEqualTo(1.06), $"seed {seed}");
            }
        }

        /// <summary>Arm circles, not the turn: on the turn, B at 120° gets its clock 4 frames off (134 ms) and a pose
        /// 8° and 35 cm off that still grades Good (a steady spin trades time for yaw); see the report in fusion.md.</summary>
        [Test]
        public void ThreeSensors_DefaultPoses_CalibrateEachAgainstA()
        {
            using var dir = new TempFolder();
            var root = Json(CliRun.Of("evaluate", "arm-circles", "--sensors", "3", "--filter", "default", "--json", "--plot", dir.File("3.png")));
            Assert.That(root.GetProperty("results").GetArrayLength(), Is.EqualTo(5), "A, B, C, fused, ideal");
            var calibrations = root.GetProperty("calibrations");
            Assert.That(calibrations.GetArrayLength(), Is.EqualTo(2));
            // The defaults: B at 120° round the performer with its clock 500 ms ahead, C at 240° and 1000 ms.
            for (int k = 0; k < 2; k++)
            {
                var c = calibrations[k];
                Assert.That(c.GetProperty("clock").GetProperty("trueOffsetMs").GetDouble(), Is.EqualTo(500.0 * (k + 1)).Within(1e-6));
                Assert.That(c.GetProperty("rotationErrorDegrees").GetDouble(), Is.LessThan(1.0), $"sensor {c.GetProperty("sensor")}");
                Assert.That(c.GetProperty("positionErrorCm").GetDouble(), Is.LessThan(2.0), $"sensor {c.GetProperty("sensor")}");
            }
            Assert.That(calibrations[0].GetProperty("truePose").GetProperty("yawDegrees").GetDouble(), Is.EqualTo(120.0).Within(0.01));
            Assert.That(calibrations[1].GetProperty("truePose").GetProperty("yawDegrees").GetDouble(), Is.EqualTo(-120.0).Within(0.01));
            AssertFusionBetweenIdealAndBetterSensor(root);
        }

        [TestCase("--pose", "1,2,3", "--pose")]
        [TestCase("--pose", "1,2,x,4", "'x'")]
        [TestCase("--clock-offset-ms", "soon", "--clock-offset-ms")]
        [TestCase("--filter", "all", "--filter all")]
        [TestCase("--noise-back", "0.5", "--noise-back")]
        [TestCase("--weights", "guessed", "'guessed' not recognized")]
        public void BadInput_IsAUsageError_NamingTheOption(string option, string value, string message)
        {
            using var dir = new TempFolder();
            var run = CliRun.Of("evaluate", "turn", "--sensors", "2", option, value, "--plot", dir.File("x.png"));
            Assert.That(run.ExitCode, Is.EqualTo(2), run.ToString());
            Assert.That(run.Error, Does.Contain(message));
        }

        [Test]
        public void MeasuredWeights_WithoutWeightedFusionOfSeveralSensors_IsAUsageError()
        {
            using var dir = new TempFolder();
            foreach (var args in new[] { new[] { "--weights", "measured" }, new[] { "--sensors", "2", "--policy", "face-vote", "--weights", "measured" } })
            {
                var all = new System.Collections.Generic.List<string> { "evaluate", "turn", "--plot", dir.File("w.png") };
                all.AddRange(args);
                var run = CliRun.Of(all.ToArray());
                Assert.That(run.ExitCode, Is.EqualTo(2), run.ToString());
                Assert.That(run.Error, Does.Contain("--weights measured"));
            }
        }

        /// <summary>B sees only the back at ×3 noise (4.5 cm per axis): the calibrator refuses, and evaluate says so
        /// (exit 1, the sensor and the calibrator's reason) instead of fusing with a bad pose.</summary>
        [Test]
        public void CalibrationRefused_IsExit1_NamingTheSensorAndTheReason()
        {
            using var dir = new TempFolder();
            // A steady turn filmed by three sensors with noise x2 side-on and x3 from behind: B's clock estimate locks
            // about 0.6 s off and the blocks of the take disagree by 25° (with two sensors at 90° or 180° this now
            // calibrates, ClockedCalibrationTests).
            var run = CliRun.Of("evaluate", "turn", "--sensors", "3", "--noise-side", "2", "--noise-back", "3",
                "--plot", dir.File("r.png"));
            Assert.That(run.ExitCode, Is.EqualTo(1), run.ToString());
            Assert.That(run.Error, Does.Contain("turn: sensor B: calibration refused (InconsistentFit)"));
            Assert.That(System.IO.File.Exists(dir.File("r.png")), Is.False, "no plot of a run that did not happen");
        }

        [Test]
        public void PoseCount_MustMatchTheSensorsAfterA()
        {
            using var dir = new TempFolder();
            var run = CliRun.Of("evaluate", "turn", "--sensors", "3", "--pose", "0,0,5,180", "--plot", dir.File("x.png"));
            Assert.That(run.ExitCode, Is.EqualTo(2), run.ToString());
            Assert.That(run.Error, Does.Contain("--pose is given 1 times").And.Contain("(2)"));
            var single = CliRun.Of("evaluate", "turn", "--pose", "0,0,5,180", "--plot", dir.File("x.png"));
            Assert.That(single.ExitCode, Is.EqualTo(2), single.ToString());
            Assert.That(single.Error, Does.Contain("--sensors 2"));
        }

        private static JsonElement Json(CliRun run)
        {
            Assert.That(run.ExitCode, Is.EqualTo(0), run.ToString());
            return JsonDocument.Parse(run.Output).RootElement.Clone();
        }

        private static void AssertCalibrated(JsonElement root, double trueOffsetMs)
        {
            var c = root.GetProperty("calibrations")[0];
            TestContext.WriteLine($"calibration: {c.GetProperty("rotationErrorDegrees").GetDouble():0.000}°, {c.GetProperty("positionErrorCm").GetDouble():0.00} cm, " +
                                  $"clock error {c.GetProperty("clock").GetProperty("errorMs").GetDouble():0.000} ms");
            Assert.That(c.GetProperty("rotationErrorDegrees").GetDouble(), Is.LessThan(1.0));
            Assert.That(c.GetProperty("positionErrorCm").GetDouble(), Is.LessThan(2.0));
            Assert.That(c.GetProperty("clock").GetProperty("trueOffsetMs").GetDouble(), Is.EqualTo(trueOffsetMs).Within(1e-6));
            // Within a frame: the estimate found the right frame pairing, not a neighbour a frame off.
            Assert.That(c.GetProperty("clock").GetProperty("errorMs").GetDouble(), Is.LessThan(33.3));
            Assert.That(c.GetProperty("clock").GetProperty("estimatedOffsetMs").GetDouble(), Is.EqualTo(trueOffsetMs).Within(33.3));
        }

        private static void AssertFusionBetweenIdealAndBetterSensor(JsonElement root)
        {
            var results = root.GetProperty("results");
            int n = results.GetArrayLength();
            double better = double.PositiveInfinity;
            for (int i = 0; i < n - 2; i++)
                better = Math.Min(better, Limbs(results[i]));
            var fused = results[n - 2];
            var ideal = results[n - 1];
            Assert.That(fused.GetProperty("label").GetString(), Is.EqualTo("fused"));
            Assert.That(ideal.GetProperty("label").GetString(), Is.EqualTo("ideal"));
            TestContext.WriteLine($"better sensor {better:0.000}°, fused {Limbs(fused):0.000}°, ideal {Limbs(ideal):0.000}°");
            Assert.That(fused.GetProperty("framesScored").GetInt32(), Is.GreaterThan(150));
            Assert.That(Limbs(fused), Is.LessThanOrEqualTo(better), "fused no worse than the better sensor alone");
            Assert.That(Limbs(ideal), Is.LessThan(better), "the ideal beats either sensor");
            Assert.That(Limbs(ideal), Is.GreaterThan(0.5), "the ideal still has noise in it");
            Assert.That(root.GetProperty("fusedOverBetterSensor").GetDouble(), Is.EqualTo(Limbs(fused) / better).Within(1e-4));
            Assert.That(fused.GetProperty("flippedFrames").GetInt32(), Is.EqualTo(0), "no left/right flip in the fused take");
        }

        private static double Limbs(JsonElement result) => result.GetProperty("limbsDegrees").GetProperty("mean").GetDouble();
    }
}
