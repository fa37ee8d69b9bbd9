// `kinectmocap calibrate`: the pose of one sensor in another's capture space from two recordings of the
// same performance (the performer's own body, no board), written as a rig file.
using System;
using System.CommandLine;
using System.Globalization;
using System.IO;
using System.Numerics;

namespace KinectMocap.Cli
{
    internal static class CalibrateCommand
    {
        public static Command Create(CliContext context)
        {
            var reference = new Argument<string>("TAKE_A")
            {
                Description = "The reference sensor's recording (take or CSV): the rig's capture space is this sensor's.",
            };
            var other = new Argument<string>("TAKE_B")
            {
                Description = "The other sensor's recording of the same performance.",
            };
            var output = new Option<string>("--out", "-o")
            {
                Description = "The rig file to write (JSON, Documentation~/calibration.md). An existing file is replaced only with --force.",
                Required = true,
                HelpName = "RIG.json",
            };
            // --clock-offset-ms is the option's old name: it read A's clock minus B's until the sign was unified (CHANGELOG).
            var clock = new Option<string>("--clock", "--clock-offset-ms")
            {
                Description = "How B's clock relates to A's: auto (default) estimates the offset from the motion both sensors see, " +
                              "exactly as fuse does (and the drift on takes over 2 minutes), first without B's pose, then again " +
                              "with the calibrated pose; none takes the timestamps as they are; a number is " + ClockOption.Convention + ".",
                DefaultValueFactory = _ => "auto",
                HelpName = "auto|none|MS",
            };
            var force = new Option<bool>("--force") { Description = "Replace an existing rig file." };
            var command = new Command("calibrate",
                "Finds where sensor B stands relative to sensor A from two recordings of one performer moving in view of " +
                "both (walk on the spot, turn, reach for 10 s or more; no board or markers): frames paired by time, joints " +
                "Tracked in both, B's left/right labels swapped back where it sees the performer's back, a robust fit " +
                "(RANSAC over frames, Horn's method). Prints B's pose in A's capture space (position in metres, yaw/pitch/roll " +
                "in degrees), the residual, the inlier share, a grade (Good, Usable, Poor: how far the pose moves when refitted on " +
                "2 s blocks of the take, not the residual, which measures the sensors' noise) and the clock offset used (estimated " +
                "from the motion unless given, with its score), and writes both sensors to the " +
                "rig file. Refuses, with exit code 1 and the reason, when the motion cannot determine the pose (too few " +
                "paired frames, the performer standing still, no consistent fit, blocks that disagree: usually a wrong clock).\n\n" +
                "Examples:\n  kinectmocap calibrate front.kmtake side.kmtake --out rig.json\n" +
                "  kinectmocap calibrate front.kmtake back.kmtake --clock 1520.5 --out rig.json --force")
            {
                reference, other, output, clock, force,
            };
            command.SetAction(result => Run(context, result.GetValue(reference)!, result.GetValue(other)!,
                result.GetValue(output)!, result.GetValue(clock)!, result.GetValue(force)));
            return command;
        }

        public static int Run(CliContext context, string pathA, string pathB, string output, string clockText, bool replace)
        {
            var inv = CultureInfo.InvariantCulture;
            var given = ClockOption.Parse(clockText, "--clock");
            if (File.Exists(output) && !replace)
                throw new CliException($"{output} already exists (pass --force to replace it)");
            var a = RecordingInput.Read(pathA);
            var b = RecordingInput.Read(pathB);
            a.WarnIfDamaged(context);
            b.WarnIfDamaged(context);
            int idA = SensorId(a);
            int idB = SensorId(b);
            if (idB == idA)
            {
                idB = idA == 65535 ? 0 : idA + 1;
                context.WriteLine($"note: both recordings are sensor {idA}; B is written to the rig as sensor {idB}");
            }
            ClockedCalibration calibration;
            try
            {
                calibration = given != null
                    ? ClockedCalibration.Given(a.Recording, b.Recording, given.Value)
                    : ClockedCalibration.Estimated(a.Recording, b.Recording);
            }
            catch (MocapFormatException e)
            {
                throw new CliException($"calibration refused (clock): {e.Message}");
            }
            var result = calibration.Result;
            context.WriteLine($"reference: {Path.GetFullPath(pathA)} (sensor {idA}, {a.Recording.Frames.Count} frames)");
            context.WriteLine($"other:     {Path.GetFullPath(pathB)} (sensor {idB}, {b.Recording.Frames.Count} frames)");
            context.WriteLine($"clock:     sensor {idB} {ClockOption.Describe(calibration.Clock)} (B minus A), " +
                              (calibration.Estimate != null ? ClockOption.Describe(calibration.Estimate)
                                  : clockText == "none" ? "as recorded (--clock none)" : "given (--clock)"));
            if (calibration.Estimate != null && calibration.Estimate.Score < 0.3)
                context.Error.WriteLine($"{KinectMocapCli.Name}: warning: the clock estimate is weak (score " +
                                        $"{calibration.Estimate.Score.ToString("0.00", inv)}); check the pose or give --clock MS");
            context.WriteLine($"paired:    {result.PairedFrames} frames");
            if (!result.Success)
                throw new CliException($"calibration refused ({result.Failure}): {result.Message}" +
                                       (given != null && clockText != "none" ? " (--clock is B's clock minus A's; before this version " +
                                           "--clock-offset-ms took A minus B: try the opposite sign, or auto)" : ""));

            var pose = result.Transform;
            YawPitchRoll(pose.Rotation, out double yaw, out double pitch, out double roll);
            string mm(double m) => (m * 1000).ToString("0.0", inv);
            string deg(double d) => (d + 0.0).ToString("0.00", inv);
            context.WriteLine($"position:  {F(pose.Position.X)}, {F(pose.Position.Y)}, {F(pose.Position.Z)} m (B's origin in A's capture space)");
            context.WriteLine($"rotation:  yaw {deg(yaw)}°, pitch {deg(pitch)}°, roll {deg(roll)}° (Unity order: roll about Z, pitch about X, yaw about Y)");
            context.WriteLine($"residual:  RMS {mm(result.RmsResidual)} mm, median {mm(result.MedianResidual)} mm");
            context.WriteLine($"inliers:   {(result.InlierShare * 100).ToString("0.0", inv)}% of the joint pairs, {result.FramesUsed} frames used, " +
                              $"B's labels swapped in {result.SwappedFrames}");
            context.WriteLine($"grade:     {result.Quality}" + (result.Blocks > 0
                ? $" (refitted on {result.Blocks} blocks of about 2 s, the farthest {deg(result.BlockDegrees)}° and {mm(result.BlockMetres)} mm " +
                  $"from the whole take's; inlier distance {mm(result.InlierThreshold)} mm)"
                : " (the take is too short to refit in blocks)"));

            var now = DateTime.UtcNow;
            var rig = new RigCalibration(idA);
            rig.Sensors.Add(SensorCalibration.Reference(idA, now));
            rig.Sensors.Add(SensorCalibration.From(idB, result, now));
            TakeFiles.WriteWhole(output, temporary => RigCalibrationFile.Save(rig, temporary), false, out _);
            context.WriteLine($"wrote {Path.GetFullPath(output)}");
            return 0;
        }

        private static string F(float v) => (v + 0f).ToString("0.0000", CultureInfo.InvariantCulture);

        /// <summary>The recording's sensor: the take header's single sensor, else the first frame's id.</summary>
        private static int SensorId(RecordingInput input)
        {
            var sensors = input.Take?.Header.Sensors;
            if (sensors != null && sensors.Count == 1)
                return sensors[0].Id;
            var frames = input.Recording.Frames;
            return frames.Count > 0 ? Math.Clamp(frames[0].SensorId, 0, 65535) : 0;
        }

        /// <summary>Unity's Euler angles in degrees: q = yaw(Y) · pitch(X) · roll(Z), so forward (+Z) is
        /// (sin yaw cos pitch, -sin pitch, cos yaw cos pitch) and roll turns right (+X) towards up.</summary>
        internal static void YawPitchRoll(Quaternion q, out double yaw, out double pitch, out double roll)
        {
            var forward = Vector3.Transform(Vector3.UnitZ, q);
            var right = Vector3.Transform(Vector3.UnitX, q);
            var up = Vector3.Transform(Vector3.UnitY, q);
            const double toDegrees = 180.0 / Math.PI;
            yaw = Math.Atan2(forward.X, forward.Z) * toDegrees;
            pitch = Math.Asin(Math.Clamp(-forward.Y, -1f, 1f)) * toDegrees;
            roll = Math.Atan2(right.Y, up.Y) * toDegrees;
        }
    }
}
