// `calibrate`: two takes of a simulated two-sensor rig give B's true pose in A's space and a rig file
// that loads; a still performer and clocks out of step are refused with exit 1 and the reason.
using System;
using System.Collections.Generic;
using System.IO;
using System.Numerics;
using NUnit.Framework;

namespace KinectMocap.Pipeline.Tests
{
    public sealed class CliCalibrateTests
    {
        // B stands 2.5 m to the side of the performer (who is 2.5 m in front of A), at A's height, looking at
        // them: its origin is (2.5, 0, 2.5) in A's space and it looks along -X, a yaw of -90° in Unity's convention.
        private static readonly Vector3 SidePosition = new Vector3(2.5f, 0f, 2.5f);

        /// <summary>Writes takes of sensor 0 at the origin and sensor 1 at the side; B's timestamps are moved by
        /// <paramref name="bClockAheadMs"/>.</summary>
        private static void WriteRig(TempFolder temp, ProceduralClip clip, double bClockAheadMs, out string a, out string b,
            SensorNoiseModel noiseModel = SensorNoiseModel.KinectV2)
        {
            var side = RigidPose.LookAt(SidePosition, new Vector3(0f, 0f, 2.5f), Vector3.UnitY);
            var sensors = new List<SimulatedSensor>
            {
                new SimulatedSensor(0, RigidPose.Identity, 31),
                new SimulatedSensor(1, side, 32) { ClockOffsetTicks = (long)Math.Round(bClockAheadMs * 1e4) },
            };
            foreach (var sensor in sensors)
                sensor.Settings.NoiseModel = noiseModel;
            var runs = new SensorSimulator(new ProceduralMotion(Mannequin.Create(), clip)) { RecordAvatarTransforms = false }.Simulate(10, sensors);
            a = temp.File("a.kmtake");
            b = temp.File("b.kmtake");
            Write(runs[0], a);
            Write(runs[1], b);
        }

        private static void Write(SimulatedRecording run, string path)
        {
            var header = new TakeHeader(JointSets.KinectV2, run.Recording.NominalRate);
            header.Sensors.Clear();
            header.Sensors.Add(new TakeSensor(run.Sensor.SensorId, Vector3.Zero, Quaternion.Identity));
            using var writer = new TakeWriter(path, header);
            foreach (var frame in run.Recording.Frames)
                writer.Append(frame);
        }

        [Test]
        public void SideSensor_PrintsItsPoseAndGrade_AndWritesARigThatLoads()
        {
            using var temp = new TempFolder();
            WriteRig(temp, ProceduralClip.Turn, 0, out var a, out var b);
            var rigPath = temp.File("rig.json");
            // The clocks are in step here (the old default); CliUnknownClockTests covers the estimated clock.
            var run = CliRun.Of("calibrate", a, b, "--out", rigPath, "--clock", "none");
            Assert.That(run.ExitCode, Is.EqualTo(0), run.ToString());
            Assert.That(run.Output, Does.Contain("grade:     Good"));
            Assert.That(CliTakes.DoubleAfter(run.Output, "yaw -"), Is.EqualTo(90).Within(1.0));
            Assert.That(run.Output, Does.Contain("position:  2.4").Or.Contain("position:  2.5"));

            var rig = RigCalibrationFile.Load(rigPath);
            Assert.That(rig.ReferenceSensorId, Is.EqualTo(0));
            Assert.That(rig.Find(0)!.Pose.Position, Is.EqualTo(Vector3.Zero));
            var side = rig.Find(1)!;
            Assert.That((side.Pose.Position - SidePosition).Length(), Is.LessThan(0.02));
            var forward = side.Pose.TransformDirection(Vector3.UnitZ);
            Assert.That(Rotations.Angle(forward, -Vector3.UnitX) * 180 / Math.PI, Is.LessThan(1.0));
            Assert.That(side.Quality, Is.EqualTo(CalibrationQuality.Good));
            Assert.That(side.Frames, Is.GreaterThan(250));
            Assert.That(side.RmsResidual, Is.GreaterThan(0).And.LessThan(0.05));

            var again = CliRun.Of("calibrate", a, b, "--out", rigPath, "--clock", "none");
            Assert.That(again.ExitCode, Is.EqualTo(1), "an existing rig file is not replaced without --force");
            Assert.That(again.Error, Does.Contain("--force"));
            Assert.That(CliRun.Of("calibrate", a, b, "--out", rigPath, "--force").ExitCode, Is.EqualTo(0), "and with the clock estimated");
        }

        [Test]
        public void ClockOffset_IgnoredNothingFits_GivenAsBMinusA_Calibrates()
        {
            using var temp = new TempFolder();
            // B's clock reads 2.5 s ahead of A's: A = B - 2500 ms. The white model's noise (σ ≈ 1.6 cm here) widens
            // WalkInPlace's thinnest spread (59 mm noise-free) past the calibrator's 70 mm volume check; with the
            // quiet fitted model this take is refused as TooLittleMotion before the clock can show.
            WriteRig(temp, ProceduralClip.WalkInPlace, 2500, out var a, out var b, SensorNoiseModel.White);
            var rigPath = temp.File("rig.json");
            var ignored = CliRun.Of("calibrate", a, b, "--out", rigPath, "--clock", "none");
            // The 10 s takes still overlap by 7.5 s, but frames paired by the wrong clock show different poses. Marching
            // on the spot 2.5 s (2.27 strides) off still leaves the torso where it was, and since the inlier distance
            // widens when no sample fits within 6 cm, the fit may find the pose anyway: then it must be right and not
            // be called Good; otherwise it is refused naming the clock.
            if (ignored.ExitCode == 0)
            {
                Assert.That((RigCalibrationFile.Load(rigPath).Find(1)!.Pose.Position - SidePosition).Length(), Is.LessThan(0.02), ignored.ToString());
                Assert.That(ignored.Output, Does.Not.Contain("grade:     Good"), ignored.ToString());
                File.Delete(rigPath);
            }
            else
            {
                Assert.That(ignored.ExitCode, Is.EqualTo(1), ignored.ToString());
                Assert.That(ignored.Error, Does.Contain("clock offset"));
                Assert.That(File.Exists(rigPath), Is.False, "nothing is written for a refused calibration");
            }

            var run = CliRun.Of("calibrate", a, b, "--out", rigPath, "--clock", "2500");
            Assert.That(run.ExitCode, Is.EqualTo(0), run.ToString());
            Assert.That((RigCalibrationFile.Load(rigPath).Find(1)!.Pose.Position - SidePosition).Length(), Is.LessThan(0.02));
        }

        [Test]
        public void StillPerformer_IsRefusedWithTheReason()
        {
            using var temp = new TempFolder();
            WriteRig(temp, ProceduralClip.Idle, 0, out var a, out var b);
            var rigPath = temp.File("rig.json");
            var run = CliRun.Of("calibrate", a, b, "--out", rigPath);
            Assert.That(run.ExitCode, Is.EqualTo(1), run.ToString());
            Assert.That(run.Error, Does.Contain("TooLittleMotion"));
            Assert.That(run.Error, Does.Contain("must move"));
            Assert.That(File.Exists(rigPath), Is.False);
        }

        [Test]
        public void BadUsage_ExitsTwo()
        {
            using var temp = new TempFolder();
            Assert.That(CliRun.Of("calibrate", "a.kmtake", "b.kmtake").ExitCode, Is.EqualTo(2), "--out is required");
            Assert.That(CliRun.Of("calibrate", "a.kmtake", "b.kmtake", "--out", temp.File("r.json"), "--clock-offset-ms", "NaN").ExitCode, Is.EqualTo(2));
            var missing = CliRun.Of("calibrate", temp.File("none.kmtake"), temp.File("none2.kmtake"), "--out", temp.File("r.json"));
            Assert.That(missing.ExitCode, Is.EqualTo(1));
            Assert.That(missing.Error, Does.Contain("no such file"));
        }

        [TestCase(0f, 0f, 0f)]
        [TestCase(-90f, 0f, 0f)]
        [TestCase(30f, 20f, -10f)]
        [TestCase(170f, -45f, 60f)]
        public void YawPitchRoll_ReadsBackUnityOrderAngles(float yaw, float pitch, float roll)
        {
            const float d = MathF.PI / 180f;
            // Unity's Quaternion.Euler: roll about Z first, then pitch about X, then yaw about Y.
            var q = Quaternion.CreateFromAxisAngle(Vector3.UnitY, yaw * d) * Quaternion.CreateFromAxisAngle(Vector3.UnitX, pitch * d)
                    * Quaternion.CreateFromAxisAngle(Vector3.UnitZ, roll * d);
            KinectMocap.Cli.CalibrateCommand.YawPitchRoll(q, out double y, out double p, out double r);
            Assert.That(y, Is.EqualTo(yaw).Within(1e-3));
            Assert.That(p, Is.EqualTo(pitch).Within(1e-3));
            Assert.That(r, Is.EqualTo(roll).Within(1e-3));
        }
    }
}
