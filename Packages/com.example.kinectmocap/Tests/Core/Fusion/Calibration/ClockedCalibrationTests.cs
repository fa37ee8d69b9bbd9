// Calibration with the clocks unknown (B 0.5 s ahead, nobody told): every clip at 90° and 180°, noisier
// views from the side and behind, and a grade that never calls a wrong fit Good.
using NUnit.Framework;

namespace KinectMocap.Tests
{
    public sealed class ClockedCalibrationTests
    {
        private const double FrameMs = 1000.0 / 30.0;

        private static void AssertWithinTarget(string what, ClockedCalibration c, SimulatedRecording b)
        {
            var r = c.Result;
            Assert.That(r.Success, Is.True, what + ": " + r.Message);
            double degrees = UnknownClockRig.Degrees(r, b), metres = UnknownClockRig.Metres(r, b), ms = UnknownClockRig.ClockErrorMs(c, b);
            TestContext.WriteLine($"{what}: {degrees:0.00}°, {metres * 100:0.00} cm, clock {ms:0.0} ms, blocks {r.BlockDegrees:0.00}° " +
                                  $"{r.BlockMetres * 100:0.0} cm, {r.Quality}");
            Assert.That(degrees, Is.LessThan(1.0), what);
            Assert.That(metres, Is.LessThan(0.02), what);
            Assert.That(System.Math.Abs(ms), Is.LessThan(FrameMs), what + ": the clock within a frame");
        }

        /// <summary>A squat is slow: its joints' trough in time is shallow, and the position refinement's quarter-frame
        /// trials, pairing B with A interpolated to different fractions of a frame (which averages A's noise by
        /// different amounts), put its minimum 10-35 ms off. Fitted through whole-frame trials it is 0.3-2.4 ms
        /// (2026-12-18, seeds 1-3); a tenth of a frame is the target. And what <c>fuse --clock auto</c> computes with
        /// the calibrated pose is the calibration's clock (no valley scan moves a squat's).</summary>
        [TestCase(90f, 1)]
        [TestCase(90f, 2)]
        [TestCase(180f, 1)]
        [TestCase(180f, 2)]
        public void Squat_ClockWithinATenthOfAFrame_AndFuseEstimatesTheSameClock(float degrees, int seed)
        {
            var runs = UnknownClockRig.Film("Squat", seed, 1f, 1f, degrees);
            var c = ClockedCalibration.Estimated(runs[0].Recording, runs[1].Recording);
            AssertWithinTarget($"Squat at {degrees}°", c, runs[1]);
            Assert.That(System.Math.Abs(UnknownClockRig.ClockErrorMs(c, runs[1])), Is.LessThan(FrameMs / 10), "a tenth of a frame");
            var fused = new ClockEstimator().Estimate(runs[0].Recording, RigidPose.Identity, runs[1].Recording, c.Result.Transform);
            Assert.That(System.Math.Abs(fused.Clock.OffsetTicks - c.Clock.OffsetTicks) / 1e4, Is.LessThan(0.1), "fuse --clock auto, ms");
        }

        /// <summary>Marching on the spot used to throw (its channels correlated negatively at the weight's lag and
        /// counted as noise), the CMU walk from behind locked 4.8 s off (B's signature needed all 16 points seen).</summary>
        [TestCase("WalkInPlace", 90f, 1)]
        [TestCase("WalkInPlace", 180f, 2)]
        [TestCase("Turn", 90f, 1)]
        [TestCase("Turn", 180f, 2)]
        [TestCase("Hop", 180f, 1)]
        [TestCase("Squat", 90f, 2)]
        [TestCase("Wave", 180f, 1)]
        [TestCase("Kick", 180f, 2)]
        [TestCase("cmu", 90f, 2)]
        [TestCase("cmu", 180f, 1)]
        public void ClocksHalfASecondApart_Unknown_WithinADegreeTwoCentimetresAndAFrame(string clip, float degrees, int seed)
        {
            var runs = UnknownClockRig.Film(clip, seed, 1f, 1f, degrees);
            AssertWithinTarget($"{clip} at {degrees}°", ClockedCalibration.Estimated(runs[0].Recording, runs[1].Recording), runs[1]);
        }

        /// <summary>Noise twice as large side-on and three times from behind: a fixed 6 cm inlier distance kept too
        /// few pairs and refused; the inlier distance now follows the data's own median.</summary>
        [TestCase("WalkInPlace", 180f, 1)]
        [TestCase("Turn", 180f, 1)]
        [TestCase("Turn", 90f, 2)]
        [TestCase("Hop", 180f, 1)]
        [TestCase("Squat", 180f, 2)]
        [TestCase("Wave", 180f, 1)]
        [TestCase("Kick", 90f, 1)]
        [TestCase("cmu", 180f, 1)]
        public void ViewDependentNoise_SideOnAndBehind_Calibrates(string clip, float degrees, int seed)
        {
            var runs = UnknownClockRig.Film(clip, seed, 2f, 3f, degrees);
            var c = ClockedCalibration.Estimated(runs[0].Recording, runs[1].Recording);
            AssertWithinTarget($"{clip} at {degrees}°, noise x2 side-on, x3 behind", c, runs[1]);
            if (degrees == 180f)
                Assert.That(c.Result.InlierThreshold, Is.GreaterThan(new CalibrationSettings().InlierThreshold), "widened to the noisier data");
            Assert.That(c.Result.InlierShare, Is.GreaterThan(0.75));
        }

        /// <summary>A steady turn with B's clock four frames off: the fit absorbs the clock as a rotation about the
        /// performer at a residual as good as the truth's, which once graded it Good 8° and 35 cm off.</summary>
        [Test]
        public void SteadyTurn_ClockFourFramesOff_IsNotGradedGood()
        {
            var runs = UnknownClockRig.Film("Turn", 1, 1f, 1f, 120f);
            var b = runs[1];
            var wrong = ClockModel.FromOffset(b.Sensor.ClockOffsetTicks + 4 * 333_333);
            var r = SensorCalibrator.Calibrate(runs[0].Recording, b.Recording, wrong);
            TestContext.WriteLine($"{r.Failure}: {UnknownClockRig.Degrees(r, b):0.00}°, {UnknownClockRig.Metres(r, b) * 100:0.0} cm, " +
                                  $"residual {r.RmsResidual * 1000:0.0} mm, blocks {r.BlockDegrees:0.00}° {r.BlockMetres * 100:0.0} cm: {r.Message}");
            Assert.That(UnknownClockRig.Degrees(r, b), Is.GreaterThan(2.0), "the clock does move the fit");
            Assert.That(r.RmsResidual, Is.LessThan(0.040), "and the residual does not show it");
            Assert.That(r.Quality, Is.Not.EqualTo(CalibrationQuality.Good));
            Assert.That(r.BlockDegrees, Is.GreaterThan(CalibrationResult.GoodBlockDegrees));

            var right = SensorCalibrator.Calibrate(runs[0].Recording, b.Recording, ClockModel.FromOffset(b.Sensor.ClockOffsetTicks));
            Assert.That(right.Quality, Is.EqualTo(CalibrationQuality.Good), right.Message);
        }

        [Test]
        public void SteadyTurn_ClockASecondOff_IsRefusedAsInconsistent()
        {
            var runs = UnknownClockRig.Film("Turn", 1, 1f, 1f, 90f);
            var b = runs[1];
            var r = SensorCalibrator.Calibrate(runs[0].Recording, b.Recording, ClockModel.FromOffset(b.Sensor.ClockOffsetTicks + 10_000_000));
            Assert.That(r.Success, Is.False);
            Assert.That(r.Failure, Is.AnyOf(CalibrationFailure.InconsistentFit, CalibrationFailure.NoConsistentFit, CalibrationFailure.AmbiguousFit), r.Message);
        }

        /// <summary>Three sensors round a steady turn (B at 120°, C at 240°), clocks unknown (with noisier views
        /// too, where the clocks lock half a second off and are refused): whatever each calibration says, Good means within a degree and 2.5 cm (the blocks cannot promise 2 cm at this noise).</summary>
        [TestCase(1, 1f, 1f)]
        [TestCase(2, 1f, 1f)]
        [TestCase(1, 2f, 3f)]
        public void ThreeSensorTurn_AGoodGradeIsAlwaysWithinTarget(int seed, float side, float back)
        {
            var runs = UnknownClockRig.Film("Turn", seed, side, back, 120f, 240f);
            for (int k = 1; k < runs.Count; k++)
            {
                var c = ClockedCalibration.Estimated(runs[0].Recording, runs[k].Recording);
                var r = c.Result;
                double degrees = UnknownClockRig.Degrees(r, runs[k]), metres = UnknownClockRig.Metres(r, runs[k]);
                TestContext.WriteLine($"sensor {k}: {r.Failure} {degrees:0.00}° {metres * 100:0.00} cm clock {UnknownClockRig.ClockErrorMs(c, runs[k]):0.0} ms " +
                                      $"blocks {r.BlockDegrees:0.00}° {r.BlockMetres * 100:0.0} cm {r.Quality}");
                if (r.Success && r.Quality == CalibrationQuality.Good)
                {
                    Assert.That(degrees, Is.LessThan(1.0), $"sensor {k} graded Good");
                    Assert.That(metres, Is.LessThan(0.025), $"sensor {k} graded Good (2.35 cm is the worst seen: C, seed 1)");
                }
                // The worst success seen: C, seed 2, 1.37° and 6 cm off, Usable (its blocks 0.52° and 2.3 cm apart).
                if (r.Success && (degrees > 2.0 || metres > 0.10))
                    Assert.That(r.Quality, Is.EqualTo(CalibrationQuality.Poor), $"sensor {k} is {degrees:0.0}° off");
            }
        }
    }
}
