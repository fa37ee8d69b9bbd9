// `kinectmocap fuse`: two takes of the same performance from two sensors, aligned in time and fused into one take.
using System;
using System.CommandLine;
using System.Globalization;
using System.IO;
using System.Numerics;

namespace KinectMocap.Cli
{
    internal static class FuseCommand
    {
        public static Command Create(CliContext context)
        {
            var takeA = new Argument<string>("TAKE_A")
            {
                Description = "The reference sensor's take (or CSV): its capture space and clock are the fused take's.",
                HelpName = "TAKE_A",
            };
            var takeB = new Argument<string>("TAKE_B") { Description = "The second sensor's take (or CSV).", HelpName = "TAKE_B" };
            var poseB = new Option<string?>("--pose-b")
            {
                Description = "Where sensor B stands in sensor A's capture space: x,y,z in metres and the yaw in degrees about +Y " +
                              "(0 = looking the same way as A, 180 = facing A). E.g. 0,0,5,180 for a sensor 5 m in front of A looking back.",
                HelpName = "X,Y,Z,YAW",
            };
            var rig = new Option<string?>("--rig")
            {
                Description = "A calibration file from `kinectmocap calibrate` giving sensor B's pose in A's space (--pose-b overrides it).",
                HelpName = "RIG",
            };
            var policy = new Option<string>("--policy")
            {
                Description = "weighted (default): every joint from both sensors, weighted by tracking state, view, distance and " +
                              "agreement, back views' left/right swap undone; face-vote: MotionCatcher's rule, the sensor that saw " +
                              "the face in more of the last 8 frames supplies the whole frame.",
                DefaultValueFactory = _ => "weighted",
                HelpName = "weighted|face-vote",
            };
            policy.AcceptOnlyFromAmong("weighted", "face-vote");
            var weights = WeightsOption.Create();
            var clock = new Option<string>("--clock")
            {
                Description = "How B's clock relates to A's: auto (default) estimates the offset from the motion both sensors see " +
                              "(and the drift on takes over 2 minutes); none takes the timestamps as they are; a number is " +
                              ClockOption.Convention + ".",
                DefaultValueFactory = _ => "auto",
                HelpName = "auto|none|MS",
            };
            var output = new Option<string>("--out", "-o")
            {
                Description = "The fused take to write (.kmtake). An existing take is never overwritten without --force.",
                Required = true,
                HelpName = "TAKE",
            };
            var force = new Option<bool>("--force") { Description = "Replace an existing take (and delete its .edits)." };

            var command = new Command("fuse",
                "Fuses two sensors' takes of one performance into one take in sensor A's space and clock: B's clock is " +
                "aligned to A's, both streams are interpolated to A's frame grid (30 fps from the earliest frame to the " +
                "latest), and each instant is fused by the policy. The fused take lists both sensors and their poses " +
                "and bakes like any take. Prints the frames, each sensor's share of the fused joints and the clock " +
                "offset and drift used. Units: metres, degrees, milliseconds.\n\n" +
                "Examples:\n  kinectmocap fuse front.kmtake back.kmtake --pose-b 0,0,5,180 --out fused.kmtake\n" +
                "  kinectmocap fuse a.kmtake b.kmtake --pose-b 2.5,0,2.5,-90 --policy face-vote --clock 500 --out fused.kmtake")
            {
                takeA, takeB, poseB, rig, policy, weights, clock, output, force,
            };
            command.SetAction(result => Run(context, result.GetValue(takeA)!, result.GetValue(takeB)!,
                result.GetValue(poseB), result.GetValue(rig),
                result.GetValue(policy)!, result.GetValue(clock)!, result.GetValue(output)!, result.GetValue(force),
                result.GetResult(weights) is { Implicit: false } ? result.GetValue(weights) : null));
            return command;
        }

        public static int Run(CliContext context, string pathA, string pathB, string? poseText, string? rigPath, string policyText, string clockText, string output, bool replace,
            string? weightsText = null)
        {
            var inv = CultureInfo.InvariantCulture;
            if (poseText == null && rigPath == null)
                throw new CliException("fuse needs sensor B's pose: --rig rig.json from `kinectmocap calibrate`, or --pose-b x,y,z,yawDeg", CliException.BadUsage);
            var pose = poseText != null ? ParsePose(poseText) : PoseFromRig(rigPath!);
            var policy = policyText == "face-vote" ? FusionPolicy.FaceVote : FusionPolicy.Weighted;
            if (policy == FusionPolicy.FaceVote && weightsText != null)
                throw new CliException($"--weights {weightsText} weighs the sensors of weighted fusion; face-vote takes one sensor's frame whole", CliException.BadUsage);
            weightsText ??= WeightsOption.Measured;
            TakeFiles.CheckNew(output, replace);
            var a = RecordingInput.Read(pathA);
            var b = RecordingInput.Read(pathB);
            a.WarnIfDamaged(context);
            b.WarnIfDamaged(context);
            foreach (var input in new[] { a, b })
            {
                if (input.Recording.JointSet != JointSets.KinectV2)
                    throw new CliException($"{input.Path}: fuse reads Kinect v2 recordings, this one is {input.Recording.JointSet}");
                if (input.Recording.Frames.Count == 0)
                    throw new CliException($"{input.Path}: no frames to fuse");
            }

            ClockModel clockB;
            string how;
            var given = ClockOption.Parse(clockText, "--clock");
            if (given != null)
            {
                clockB = given.Value;
                how = clockText == "none" ? "as recorded (--clock none)" : "given (--clock)";
            }
            else
            {
                // The routine calibrate ends on, so the clock matches the one it printed for this pose.
                var estimate = ClockedCalibration.ClockForPose(a.Recording, b.Recording, pose);
                clockB = estimate.Clock;
                how = ClockOption.Describe(estimate);
                if (estimate.Score < 0.3)
                    context.Error.WriteLine($"{KinectMocapCli.Name}: warning: the clock estimate is weak (score {estimate.Score.ToString("0.00", inv)}); " +
                                            "check the fused take or give --clock MS");
            }

            var run = RecordingFusion.Run(new[] { a.Recording, b.Recording }, new[] { RigidPose.Identity, pose }, new[] { ClockModel.Identity, clockB }, policy, WeightsOption.Settings(weightsText));
            if (run.Recording.Frames.Count == 0)
                throw new CliException("the two takes share no instant to fuse");

            var header = new TakeHeader(JointSets.KinectV2, a.Recording.NominalRate) { StartUtc = a.Take?.Header.StartUtc ?? DateTime.MinValue };
            header.Sensors.Clear();
            header.Sensors.Add(new TakeSensor(0, Vector3.Zero, Quaternion.Identity));
            header.Sensors.Add(new TakeSensor(1, pose.Position, pose.Rotation));
            var p = header.Properties;
            p["source"] = "kinectmocap fuse";
            p["fusion.policy"] = policyText;
            p["fusion.reference"] = "sensor 0";
            p["fusion.sensor.0"] = Path.GetFileName(pathA);
            p["fusion.sensor.1"] = Path.GetFileName(pathB);
            p["fusion.sensor.1.pose"] = poseText ?? $"from {Path.GetFileName(rigPath)}: {pose}";
            p["fusion.sensor.1.clock-offset-ms"] = (clockB.OffsetTicks / 10_000.0).ToString("0.###", inv);
            p["fusion.sensor.1.clock-drift-ppm"] = clockB.DriftPpm.ToString("0.#", inv);
            p["fusion.clock"] = clockText;
            if (policy == FusionPolicy.Weighted)
                p["fusion.weights"] = weightsText;
            long bytes = SimulateCommand.WriteTake(run.Recording, header, output, true, out _);

            context.WriteLine($"fused {Path.GetFileName(pathA)} + {Path.GetFileName(pathB)} ({policyText})");
            context.WriteLine($"frames:  {run.Recording.Frames.Count} over {run.Recording.Duration.ToString("0.000", inv)} s" +
                              (run.SilentInstants > 0 ? $", {run.SilentInstants} instants with no sensor left out" : ""));
            context.WriteLine($"clock:   sensor 1 offset {(clockB.OffsetTicks / 10_000.0).ToString("0.0##", inv)} ms, drift " +
                              $"{clockB.DriftPpm.ToString("0.0", inv)} ppm, {how}");
            context.WriteLine($"shares:  sensor 0 {(100 * run.ContributionShares[0]).ToString("0.0", inv)}%, sensor 1 " +
                              $"{(100 * run.ContributionShares[1]).ToString("0.0", inv)}% of fused joints");
            context.WriteLine($"wrote {Path.GetFullPath(output)} ({bytes} bytes)");
            return 0;
        }

        /// <summary>"x,y,z,yawDeg" -> a pose at (x, y, z) turned yaw degrees about +Y (Unity's sense: 90 looks along +X).</summary>
        /// <summary>Sensor B's pose from a rig file: the entry of the sensor that is not the reference.</summary>
        private static RigidPose PoseFromRig(string path)
        {
            if (!File.Exists(path))
                throw new CliException($"{path}: no such file");
            var rig = RigCalibrationFile.Load(path);
            foreach (var sensor in rig.Sensors)
                if (sensor.SensorId != rig.ReferenceSensorId)
                    return sensor.Pose;
            throw new MocapFormatException("the rig lists no sensor besides the reference", path);
        }

        internal static RigidPose ParsePose(string text)
        {
            var parts = text.Split(',');
            var v = new float[4];
            if (parts.Length != 4)
                throw new CliException($"--pose-b is x,y,z,yawDeg (four numbers), not '{text}'", CliException.BadUsage);
            for (int i = 0; i < 4; i++)
                if (!float.TryParse(parts[i].Trim(), NumberStyles.Float, CultureInfo.InvariantCulture, out v[i]) || !float.IsFinite(v[i]))
                    throw new CliException($"--pose-b: '{parts[i]}' is not a number (x,y,z in metres, yaw in degrees)", CliException.BadUsage);
            return new RigidPose(new Vector3(v[0], v[1], v[2]), Quaternion.CreateFromAxisAngle(Vector3.UnitY, v[3] * MathF.PI / 180f));
        }
    }
}
