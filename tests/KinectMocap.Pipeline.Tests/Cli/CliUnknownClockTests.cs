// `calibrate` then `fuse` with B's clock 0.5 s ahead and not given: turning, hopping and the CMU walk
// calibrate within 1° and 2 cm and fuse; both commands print and take the offset with one sign (B minus A).
using System;
using System.Globalization;
using System.Numerics;
using System.Text.RegularExpressions;
using KinectMocap.Tests;
using NUnit.Framework;

namespace KinectMocap.Pipeline.Tests
{
    public sealed class CliUnknownClockTests
    {
        private const double BAheadMs = 500;

        /// <summary>90° apart: B 2.5 m to the performer's side (+X), looking along -X.</summary>
        private static readonly RigidPose Side = RigidPose.LookAt(new Vector3(2.5f, 0f, 2.5f), new Vector3(0f, 0f, 2.5f), Vector3.UnitY);

        private static IMotion Motion(string clip)
        {
            if (clip != "cmu-131_01")
                return new ProceduralMotion(Mannequin.Create(), (ProceduralClip)Enum.Parse(typeof(ProceduralClip), clip));
            var document = BvhReader.Read(SharedData.Require("bvh/cmu/131_01.bvh"));
            document.UnitScale = BvhDocument.CmuUnitScale;
            return new BvhMotion(document, null, startAtOrigin: true);
        }

        /// <summary>Takes of A at the origin and B at <see cref="Side"/> whose clock reads 0.5 s ahead and a
        /// third of a frame out of phase. Walking is marching on the spot (whose clock estimate used to throw: its
        /// half-stride read as noise) and the CMU clip.</summary>
        private static void WriteTakes(TempFolder temp, string clip, out string a, out string b)
        {
            var motion = Motion(clip);
            var sensorA = new SimulatedSensor(0, RigidPose.Identity, 41);
            var sensorB = new SimulatedSensor(1, Side, 42) { ClockOffsetTicks = (long)(BAheadMs * 1e4), PhaseTicks = 111_111 };
            var simulator = new SensorSimulator(motion) { RecordAvatarTransforms = false };
            double seconds = 12;
            if (clip == "cmu-131_01")
            {
                // The CMU walk comes 2.6 m towards A: start it 3.8 m away so it stays in both views.
                simulator.PerformerPosition = new Vector3(0f, -1f, 3.8f);
                sensorB.Pose = RigidPose.LookAt(new Vector3(2.5f, 0f, 2.5f), new Vector3(0f, 0f, 2.5f), Vector3.UnitY);
                seconds = Math.Min(12, motion.Duration);
            }
            var runs = simulator.Simulate(seconds, new[] { sensorA, sensorB });
            a = temp.File("a.kmtake");
            b = temp.File("b.kmtake");
            Take.FromRecording(runs[0].Recording).Write(a);
            Take.FromRecording(runs[1].Recording).Write(b);
        }

        private static double Ms(string output, string pattern)
        {
            var m = Regex.Match(output, pattern);
            Assert.That(m.Success, Is.True, output);
            return double.Parse(m.Groups[1].Value, CultureInfo.InvariantCulture);
        }

        [TestCase("WalkInPlace")]
        [TestCase("Turn")]
        [TestCase("Hop")]
        [TestCase("cmu-131_01")]
        public void ClocksHalfASecondApart_Unknown_CalibrateAndFuse_Succeed(string clip)
        {
            using var temp = new TempFolder();
            WriteTakes(temp, clip, out var a, out var b);
            string rig = temp.File("rig.json"), fused = temp.File("fused.kmtake");
            var calibrated = CliRun.Of("calibrate", a, b, "--out", rig);
            TestContext.WriteLine(calibrated.Output);
            Assert.That(calibrated.ExitCode, Is.EqualTo(0), calibrated.ToString());
            Assert.That(calibrated.Output, Does.Contain("estimated from the motion (score"));
            Assert.That(Ms(calibrated.Output, @"clock:     sensor 1 offset (-?[0-9.]+) ms"), Is.EqualTo(BAheadMs).Within(10));
            var pose = RigCalibrationFile.Load(rig).Find(1)!.Pose;
            double metres = (pose.Position - Side.Position).Length();
            double degrees = Rotations.Angle(pose.Rotation, Side.Rotation) * 180 / Math.PI;
            TestContext.WriteLine($"{clip}: calibration off by {metres * 100:0.00} cm, {degrees:0.00}°");
            Assert.That(metres, Is.LessThan(0.02));
            Assert.That(degrees, Is.LessThan(1.0));

            var run = CliRun.Of("fuse", a, b, "--rig", rig, "--out", fused);
            Assert.That(run.ExitCode, Is.EqualTo(0), run.ToString());
            Assert.That(Ms(run.Output, @"clock:   sensor 1 offset (-?[0-9.]+) ms"), Is.EqualTo(BAheadMs).Within(10));
            Assert.That(TakeReader.ReadAll(fused).Frames.Count, Is.GreaterThan(240), "8 s of the CMU walk, 12 s of the others");
        }

        [Test]
        public void KnownOffset_OneSign_CalibrateAndFuseAgree()
        {
            using var temp = new TempFolder();
            // A hop (2 s loop) rather than the turn: a 1 s error on a steady 60°/s turn is just a rotation, which fits.
            WriteTakes(temp, "Hop", out var a, out var b);
            string rig = temp.File("rig.json");
            string given = BAheadMs.ToString(CultureInfo.InvariantCulture);
            var auto = CliRun.Of("calibrate", a, b, "--out", rig);
            Assert.That(auto.ExitCode, Is.EqualTo(0), auto.ToString());
            double calibrateEstimate = Ms(auto.Output, @"clock:     sensor 1 offset (-?[0-9.]+) ms");

            var fuseAuto = CliRun.Of("fuse", a, b, "--rig", rig, "--out", temp.File("auto.kmtake"));
            Assert.That(fuseAuto.ExitCode, Is.EqualTo(0), fuseAuto.ToString());
            double fuseEstimate = Ms(fuseAuto.Output, @"clock:   sensor 1 offset (-?[0-9.]+) ms");
            Assert.That(calibrateEstimate, Is.EqualTo(BAheadMs).Within(10), "B's clock reads ahead: positive, B minus A");
            Assert.That(fuseEstimate, Is.EqualTo(calibrateEstimate).Within(0.01), "fuse computes the very estimate calibrate printed");

            var withGiven = CliRun.Of("calibrate", a, b, "--out", rig, "--force", "--clock", given);
            Assert.That(withGiven.ExitCode, Is.EqualTo(0), withGiven.ToString());
            Assert.That(Ms(withGiven.Output, @"clock:     sensor 1 offset (-?[0-9.]+) ms"), Is.EqualTo(BAheadMs));
            Assert.That(withGiven.Output, Does.Contain("given (--clock)"));
            var oldName = CliRun.Of("calibrate", a, b, "--out", rig, "--force", "--clock-offset-ms", given);
            Assert.That(oldName.ExitCode, Is.EqualTo(0), "the old option name takes the new sign: " + oldName);
            var fuseGiven = CliRun.Of("fuse", a, b, "--rig", rig, "--clock", given, "--out", temp.File("given.kmtake"));
            Assert.That(fuseGiven.ExitCode, Is.EqualTo(0), fuseGiven.ToString());
            Assert.That(Ms(fuseGiven.Output, @"clock:   sensor 1 offset (-?[0-9.]+) ms"), Is.EqualTo(BAheadMs));

            var wrongSign = CliRun.Of("calibrate", a, b, "--out", rig, "--force", "--clock", "-" + given);
            Assert.That(wrongSign.ExitCode, Is.EqualTo(1), wrongSign.ToString());
            Assert.That(wrongSign.Error, Does.Contain("B's clock minus A's"));
        }
    }
}
