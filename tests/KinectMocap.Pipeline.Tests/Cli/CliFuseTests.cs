// `fuse`: two simulated sensors' takes (front and back, B's clock 0.5 s ahead) become one take whose header
// lists both sensors, whose frames follow the performer in A's space, and which `bake` accepts; the clock
// offset is estimated, taken as given or left alone; bad options are refused.
using System;
using System.Globalization;
using System.IO;
using System.Numerics;
using System.Text.RegularExpressions;
using KinectMocap.Cli;
using KinectMocap.Tests;
using NUnit.Framework;

namespace KinectMocap.Pipeline.Tests
{
    public sealed class CliFuseTests
    {
        /// <summary>A turn seen by a sensor at the origin and one 5 m in front of it looking back (pose 0,0,5,180),
        /// whose clock reads 0.5 s ahead; written as takes A and B. Returns the performer's truth run of sensor A.</summary>
        private static SimulatedRecording WriteTakes(string a, string b, double seconds = 8)
        {
            var motion = new ProceduralMotion(Mannequin.Create(), ProceduralClip.Turn);
            var front = new SimulatedSensor(0, RigidPose.Identity, 3);
            var back = new SimulatedSensor(0, new RigidPose(new Vector3(0f, 0f, 5f), Quaternion.CreateFromAxisAngle(Vector3.UnitY, MathF.PI)), 4)
            {
                ClockOffsetTicks = 5_000_000,
                PhaseTicks = 120_000,
            };
            var runs = new SensorSimulator(motion) { RecordAvatarTransforms = false }.Simulate(seconds, new[] { front, back });
            Take.FromRecording(runs[0].Recording).Write(a);
            Take.FromRecording(runs[1].Recording).Write(b);
            return runs[0];
        }

        private static double ClockOffsetMs(string output)
        {
            var m = Regex.Match(output, @"clock:   sensor 1 offset (-?[0-9.]+) ms");
            Assert.That(m.Success, Is.True, output);
            return double.Parse(m.Groups[1].Value, CultureInfo.InvariantCulture);
        }

        [Test]
        public void Weighted_EstimatesTheOffset_WritesATakeWithBothSensors_ThatBakes()
        {
            using var temp = new TempFolder();
            string a = temp.File("a.kmtake"), b = temp.File("b.kmtake"), fused = temp.File("fused.kmtake");
            var truth = WriteTakes(a, b);
            var run = CliRun.Of("fuse", a, b, "--pose-b", "0,0,5,180", "--out", fused);
            Assert.That(run.ExitCode, Is.EqualTo(0), run.ToString());
            // B's clock is 0.5 s ahead. On an 8 s turn the estimate comes out 5 to 17 ms early depending on the
            // seeds (12 s takes: within 1 ms): see Documentation~/fusion.md, "Clock offsets".
            Assert.That(ClockOffsetMs(run.Output), Is.EqualTo(500).Within(20));
            Assert.That(run.Output, Does.Contain("estimated from the motion"));

            var take = TakeReader.ReadAll(fused);
            Assert.That(take.Report!.IsClean, Is.True);
            Assert.That(take.Header.Sensors.Count, Is.EqualTo(2));
            Assert.That(take.Header.Sensors[1].Position.Z, Is.EqualTo(5f).Within(1e-6f));
            Assert.That(Vector3.Transform(Vector3.UnitZ, take.Header.Sensors[1].Rotation).Z, Is.EqualTo(-1f).Within(1e-5f), "B looks back along -Z");
            Assert.That(take.Header.Properties["fusion.policy"], Is.EqualTo("weighted"));
            // 8 s of A's 30 fps grid, both ends (B starts 4 ms later and ends with A, so nothing is added at the ends).
            int frames = CliTakes.IntAfter(run.Output, "frames:  ");
            Assert.That(frames, Is.EqualTo(take.Frames.Count));
            Assert.That(frames, Is.InRange(240, 242));
            Assert.That(CliTakes.DoubleAfter(run.Output, "sensor 0 "), Is.GreaterThan(50));
            Assert.That(CliTakes.DoubleAfter(run.Output, "%, sensor 1 "), Is.GreaterThan(50));
            // The fused performer is where the truth is, in A's space: fused frame k is A's frame k (its grid starts
            // at A's first frame, within 2 ms of jitter); the mean hips error stays at the noise level (σ 1.6 cm per axis).
            double sum = 0;
            int compared = 0;
            foreach (var t in truth.Truth)
            {
                if (t.FrameIndex >= take.Frames.Count)
                    continue;
                sum += Vector3.Distance(take.Frames[(int)t.FrameIndex].Bodies[0].Positions[(int)KinectV2Joint.SpineBase], t.Body.Positions[(int)KinectV2Joint.SpineBase]);
                compared++;
            }
            Assert.That(compared, Is.GreaterThan(200));
            Assert.That(sum / compared, Is.LessThan(0.02));

            var bvh = temp.File("fused.bvh");
            var bake = CliRun.Of("bake", fused, "--out", bvh);
            Assert.That(bake.ExitCode, Is.EqualTo(0), bake.ToString());
            Assert.That(BvhReader.Read(bvh).FrameCount, Is.EqualTo(take.Frames.Count));
        }

        [Test]
        public void ClockNoneAndGiven_AreUsedAsSaid_AndFaceVoteIsRecorded()
        {
            using var temp = new TempFolder();
            string a = temp.File("a.kmtake"), b = temp.File("b.kmtake");
            WriteTakes(a, b, 4);
            var none = CliRun.Of("fuse", a, b, "--pose-b", "0,0,5,180", "--clock", "none", "--out", temp.File("n.kmtake"));
            Assert.That(none.ExitCode, Is.EqualTo(0), none.ToString());
            Assert.That(ClockOffsetMs(none.Output), Is.EqualTo(0));
            // Unaligned, B's frames stamped 0.5 s late extend the grid by 0.5 s.
            Assert.That(CliTakes.IntAfter(none.Output, "frames:  "), Is.InRange(135, 137));

            var given = CliRun.Of("fuse", a, b, "--pose-b", "0,0,5,180", "--clock", "500", "--policy", "face-vote", "--out", temp.File("g.kmtake"));
            Assert.That(given.ExitCode, Is.EqualTo(0), given.ToString());
            Assert.That(ClockOffsetMs(given.Output), Is.EqualTo(500));
            Assert.That(given.Output, Does.Contain("given (--clock)"));
            var take = TakeReader.ReadAll(temp.File("g.kmtake"));
            Assert.That(take.Header.Properties["fusion.policy"], Is.EqualTo("face-vote"));
            Assert.That(take.Header.Properties["fusion.sensor.1.clock-offset-ms"], Is.EqualTo("500"));
            Assert.That(take.Frames.Count, Is.InRange(120, 122));
        }

        /// <summary>Measured weights are the default and --weights view the view rule: they differ once the noise is
        /// measured, half a second in (before that too, where B's samples are blends: measured weighs a blend by what
        /// it keeps of the noise); each take records which; --weights is refused with the face vote.</summary>
        [Test]
        public void MeasuredWeights_AreTheDefault_ChangeTheFusedJoints_AreRecorded_AndNeedTheWeightedPolicy()
        {
            using var temp = new TempFolder();
            string a = temp.File("a.kmtake"), b = temp.File("b.kmtake");
            WriteTakes(a, b, 4);
            var view = CliRun.Of("fuse", a, b, "--pose-b", "0,0,5,180", "--clock", "500", "--weights", "view", "--out", temp.File("v.kmtake"));
            var measured = CliRun.Of("fuse", a, b, "--pose-b", "0,0,5,180", "--clock", "500", "--out", temp.File("m.kmtake"));
            var given = CliRun.Of("fuse", a, b, "--pose-b", "0,0,5,180", "--clock", "500", "--weights", "measured", "--out", temp.File("g.kmtake"));
            Assert.That(given.ExitCode, Is.EqualTo(0), given.ToString());
            Assert.That(view.ExitCode, Is.EqualTo(0), view.ToString());
            Assert.That(measured.ExitCode, Is.EqualTo(0), measured.ToString());
            var v = TakeReader.ReadAll(temp.File("v.kmtake"));
            var m = TakeReader.ReadAll(temp.File("m.kmtake"));
            Assert.That(v.Header.Properties["fusion.weights"], Is.EqualTo("view"));
            Assert.That(m.Header.Properties["fusion.weights"], Is.EqualTo("measured"));
            Assert.That(m.Frames.Count, Is.EqualTo(v.Frames.Count));
            var wrist = (int)KinectV2Joint.WristLeft;
            Assert.That(m.Frames[60].Bodies[0].Positions[wrist], Is.Not.EqualTo(v.Frames[60].Bodies[0].Positions[wrist]));
            Assert.That(TakeReader.ReadAll(temp.File("g.kmtake")).Frames[60].Bodies[0].Positions[wrist], Is.EqualTo(m.Frames[60].Bodies[0].Positions[wrist]),
                "--weights measured is the default");

            var vote = CliRun.Of("fuse", a, b, "--pose-b", "0,0,5,180", "--policy", "face-vote", "--weights", "measured", "--out", temp.File("f.kmtake"));
            Assert.That(vote.ExitCode, Is.EqualTo(2), vote.ToString());
            Assert.That(vote.Error, Does.Contain("--weights measured"));
        }

        /// <summary>evaluate's CMU walk with B at 90° and noise x2 side-on, x3 from behind (seed 1): the fused take's
        /// labels are right, and `bake` keeps them for a take marked as weighted fusion's; the same frames in a take
        /// without the mark get the single-sensor turn-around correction. Which frames that swaps depends on the noise and
        /// the calibration, so halfway through the performer is turned about at once (labels kept), the jump the
        /// correction always answers with a swap.</summary>
        [Test]
        public void AWeightedFusedTake_IsBakedWithoutTheTurnAroundCorrection()
        {
            var document = BvhReader.Read(SharedData.Require("bvh/cmu/131_01.bvh"));
            document.UnitScale = AvatarLoader.GuessUnitScale(document, out _);
            var motion = new BvhMotion(document, null, startAtOrigin: true, name: "131_01");
            var noise = EvaluateCommand.SensorSettings(1.5f, 3f);
            noise.SideNoiseScale = 2f;
            noise.BackNoiseScale = 3f;
            var b = new SimulatedSensor(1, new RigidPose(new Vector3(-3f, 0f, 3f), Quaternion.CreateFromAxisAngle(Vector3.UnitY, MathF.PI / 2)), 2)
            {
                Settings = EvaluateCommand.SensorSettings(1.5f, 3f),
                ClockOffsetTicks = 5_000_000,
                PhaseTicks = FrameRate.Kinect30.TicksOfFrame(1) / 2,
            };
            b.Settings.SideNoiseScale = 2f;
            b.Settings.BackNoiseScale = 3f;
            var rig = new RigEvaluator(motion, new EvaluationSettings { Sensor = noise, Distance = 3f, Seed = 1 }, new[] { b });
            var fusedFrames = rig.Fusion.Recording;
            TurnAboutOnTheSpot(fusedFrames, fusedFrames.Frames.Count / 2);
            using var temp = new TempFolder();
            var marked = Take.FromRecording(fusedFrames);
            marked.Header.Properties["fusion.policy"] = "weighted";
            marked.Write(temp.File("fused.kmtake"));
            Take.FromRecording(fusedFrames).Write(temp.File("plain.kmtake"));
            foreach (var name in new[] { "fused", "plain" })
            {
                var bake = CliRun.Of("bake", temp.File(name + ".kmtake"), "--avatar", "mannequin", "--filter", "none", "--out", temp.File(name + ".bvh"));
                Assert.That(bake.ExitCode, Is.EqualTo(0), bake.ToString());
            }
            var expected = RecordingResampler.Resample(fusedFrames);
            double kept = LimbDirections.WorstDegrees(BvhReader.Read(temp.File("fused.bvh")), expected, expected.Frames.Count * 4, out var where);
            double swapped = LimbDirections.WorstDegrees(BvhReader.Read(temp.File("plain.bvh")), expected, expected.Frames.Count * 4, out _);
            TestContext.WriteLine($"worst limb direction against the fused joints: marked take {kept:0.0}° ({where}), unmarked {swapped:0.0}°");
            Assert.That(kept, Is.LessThan(30.0), "the fused labels kept, at " + where);
            Assert.That(swapped, Is.GreaterThan(90.0), "the turn-around correction swaps them in an unmarked take");
        }

        /// <summary>From frame <paramref name="from"/> on, every body is turned half round about the vertical
        /// through its SpineBase, labels kept: the heading jumps by 180° at once, which a single Kinect v2 reports only
        /// when it swaps the labels, so the turn-around correction swaps them (wrongly here, as it would in a
        /// correctly labelled fused take), and the bake of a take that says it was fused must not.</summary>
        private static void TurnAboutOnTheSpot(BodyRecording recording, int from)
        {
            for (int f = from; f < recording.Frames.Count; f++)
                foreach (var body in recording.Frames[f].Bodies)
                {
                    var centre = body.Positions[(int)KinectV2Joint.SpineBase];
                    for (int j = 0; j < body.Positions.Length; j++)
                    {
                        var p = body.Positions[j];
                        body.Positions[j] = new Vector3(2 * centre.X - p.X, p.Y, 2 * centre.Z - p.Z);
                    }
                }
        }

        [TestCase("--policy", "best")]
        [TestCase("--clock", "soon")]
        [TestCase("--pose-b", "1,2,3")]
        [TestCase("--pose-b", "1,2,x,4")]
        [TestCase("--out")]
        public void BadOptions_Exit2_AndWriteNothing(params string[] bad)
        {
            using var temp = new TempFolder();
            string a = temp.File("a.kmtake"), b = temp.File("b.kmtake"), fused = temp.File("f.kmtake");
            WriteTakes(a, b, 2);
            var args = new System.Collections.Generic.List<string> { "fuse", a, b };
            if (bad[0] != "--pose-b")
                args.AddRange(new[] { "--pose-b", "0,0,5,180" });
            if (bad[0] != "--out")
                args.AddRange(new[] { "--out", fused });
            args.AddRange(bad);
            var run = CliRun.Of(args.ToArray());
            Assert.That(run.ExitCode, Is.EqualTo(2), run.ToString());
            Assert.That(run.Error, Does.StartWith("kinectmocap: error: "));
            Assert.That(File.Exists(fused), Is.False);
        }

        [Test]
        public void MissingPose_Exits2_ExistingOutput_Exits1_MissingInput_Exits1()
        {
            using var temp = new TempFolder();
            string a = temp.File("a.kmtake"), b = temp.File("b.kmtake"), fused = temp.File("f.kmtake");
            WriteTakes(a, b, 2);
            var noPose = CliRun.Of("fuse", a, b, "--out", fused);
            Assert.That(noPose.ExitCode, Is.EqualTo(2), noPose.ToString());
            Assert.That(noPose.Error, Does.Contain("--pose-b"));
            File.WriteAllText(fused, "x");
            var exists = CliRun.Of("fuse", a, b, "--pose-b", "0,0,5,180", "--out", fused);
            Assert.That(exists.ExitCode, Is.EqualTo(1), exists.ToString());
            Assert.That(exists.Error, Does.Contain("--force"));
            var missing = CliRun.Of("fuse", a, temp.File("nope.kmtake"), "--pose-b", "0,0,5,180", "--out", temp.File("g.kmtake"));
            Assert.That(missing.ExitCode, Is.EqualTo(1), missing.ToString());
            Assert.That(missing.Error, Does.Contain("nope.kmtake: no such file"));
        }

        [Test]
        public void CalibrateThenFuseWithTheRig_UsesTheCalibratedPose()
        {
            using var temp = new TempFolder();
            string a = temp.File("a.kmtake"), b = temp.File("b.kmtake"), rig = temp.File("rig.json"), fused = temp.File("fused.kmtake");
            WriteTakes(a, b, seconds: 10);
            var calibrated = CliRun.Of("calibrate", a, b, "--clock", "500", "--out", rig);
            Assert.That(calibrated.ExitCode, Is.EqualTo(0), calibrated.ToString());
            var run = CliRun.Of("fuse", a, b, "--rig", rig, "--clock", "500", "--out", fused);
            Assert.That(run.ExitCode, Is.EqualTo(0), run.ToString());
            var take = TakeReader.ReadAll(fused);
            // The simulated back sensor stands 5 m in front of A, looking back: the rig found it there.
            Assert.That(take.Header.Sensors[1].Position.Z, Is.EqualTo(5f).Within(0.05f));
            Assert.That(Vector3.Transform(Vector3.UnitZ, take.Header.Sensors[1].Rotation).Z, Is.EqualTo(-1f).Within(0.01f));
        }
    }
}
