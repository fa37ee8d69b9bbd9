// `kinectmocap evaluate --sensors N`: several simulated sensors, calibrated and fused as a user would, each
// stage scored against the truth and the fusion against the ideal (the core's RigEvaluator).
using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Numerics;
using System.Text;
using System.Text.Json;
using KinectMocap.Cli.Rendering;

namespace KinectMocap.Cli
{
    internal static class EvaluateSensors
    {
        public const int MaxSensors = 4;

        /// <summary>White noise σ per axis at the performer's distance when --noise-cm is not given, cm (the issue's figure).</summary>
        public const float DefaultNoiseCentimetres = 1.5f;

        /// <summary>B's simulated clock offset by default, ms (C twice it, D three times): unknown to calibration and fusion.</summary>
        public const double DefaultClockStepMilliseconds = 500.0;

        public static int Run(CliContext context, EvaluateCommand.Options o, AvatarDefinition avatar, string avatarText,
            IMotion motion, string motionName, string motionText, string plotPath)
        {
            var inv = CultureInfo.InvariantCulture;
            int others = o.Sensors - 1;
            if (EvaluateCommand.IsAll(o.Filter))
                throw new CliException("--filter all compares presets on one sensor: with --sensors give one preset", CliException.BadUsage);
            CheckCount("--pose", o.Poses.Length, others);
            CheckCount("--clock-offset-ms", o.ClockOffsets.Length, others);
            CheckCount("--clock-drift-ppm", o.ClockDrifts.Length, others);
            float noiseCm = o.NoiseCentimetres ?? DefaultNoiseCentimetres;
            var noise = EvaluateCommand.SensorSettings(noiseCm, o.Distance);
            noise.SideNoiseScale = o.SideNoise;
            noise.BackNoiseScale = o.BackNoise;

            var sensors = new List<SimulatedSensor>();
            for (int k = 1; k < o.Sensors; k++)
            {
                var pose = o.Poses.Length > 0 ? ParsePose(o.Poses[k - 1]) : AroundThePerformer(k, o.Sensors, o.Distance);
                double offsetMs = o.ClockOffsets.Length > 0 ? Number("--clock-offset-ms", o.ClockOffsets[k - 1], 1e8) : DefaultClockStepMilliseconds * k;
                double drift = o.ClockDrifts.Length > 0 ? Number("--clock-drift-ppm", o.ClockDrifts[k - 1], 1000) : 0.0;
                sensors.Add(new SimulatedSensor(k, pose, o.Seed + k)
                {
                    Settings = EvaluateCommand.SensorSettings(noiseCm, o.Distance),
                    ClockOffsetTicks = (long)Math.Round(offsetMs * 10_000.0),
                    DriftPpm = drift,
                    // Unsynchronised sensors' frame grids fall anywhere against each other (facts L7): spread over a frame.
                    PhaseTicks = FrameRate.Kinect30.TicksOfFrame(1) * k / o.Sensors,
                });
                sensors[k - 1].Settings.SideNoiseScale = o.SideNoise;
                sensors[k - 1].Settings.BackNoiseScale = o.BackNoise;
            }
            var settings = new EvaluationSettings { Sensor = noise, Distance = o.Distance, Seed = o.Seed, Backfacing = o.Backfacing };
            var policy = o.Policy == "face-vote" ? FusionPolicy.FaceVote : FusionPolicy.Weighted;
            RigEvaluator rig;
            RigEvaluationResult result;
            try
            {
                rig = new RigEvaluator(motion, settings, sensors, policy, WeightsOption.Settings(o.Weights ?? WeightsOption.Measured));
                result = rig.Evaluate(avatar, new BakeSettings { Filter = OfflineBaker.ParseFilter(o.Filter) }, o.Live);
            }
            catch (InvalidOperationException e)
            {
                throw new CliException($"{o.Motion}: {e.Message}");
            }
            var all = new List<EvaluationResult>(result.Sensors) { result.Fused, result.Ideal };

            string views = o.SideNoise == 1f && o.BackNoise == 1f ? "" :
                $" (x{o.SideNoise.ToString("0.##", inv)} side-on, x{o.BackNoise.ToString("0.##", inv)} from behind)";
            string how = o.Live ? "live (forwards, frame by frame)" : "offline bake";
            string subtitle = $"{motionText} onto {avatarText}; {o.Sensors} sensors, white noise {noiseCm.ToString("0.##", inv)} cm{views} " +
                              $"at {o.Distance.ToString("0.0#", inv)} m; {o.Policy} fusion; filter {o.Filter.ToLowerInvariant()}; seed {o.Seed}; {how}; " +
                              $"{rig.Fusion.Recording.Frames.Count} fused frames";
            var canvas = EvaluationPlot.Render($"kinectmocap evaluate {motionName} --sensors {o.Sensors}", subtitle, all);
            EvaluateCommand.WritePng(canvas, plotPath);

            if (o.Json)
            {
                context.Output.Write(ToJson(o, motionName, avatarText, noiseCm, rig, result, Path.GetFullPath(plotPath)));
                return 0;
            }
            context.WriteLine($"evaluated {subtitle}");
            for (int k = 0; k < o.Sensors; k++)
                context.WriteLine($"sensor {RigEvaluator.Name(k)}: {Describe(rig.Runs[k].Sensor.Pose)}, clock " +
                                  $"{ClockOption.Describe(new ClockModel(rig.Runs[k].Sensor.ClockOffsetTicks, rig.Runs[k].Sensor.ClockRate))}" +
                                  $"{(k == 0 ? " (the reference)" : $" ({RigEvaluator.Name(k)} minus A; not told to calibrate or fuse)")}, " +
                                  $"{rig.Runs[k].Recording.Frames.Count} frames");
            EvaluateCommand.WriteTable(context, all);
            context.WriteLine($"sensor alone: in its own space and clock against the truth it saw; fused and ideal: in A's space on A's frame grid");
            context.WriteLine($"fused limbs: x{EvaluateCommand.N(result.Fused.LimbMeanDegrees / result.BetterSensorLimbMeanDegrees, "0.000")} the better sensor, " +
                              $"x{EvaluateCommand.N(result.Fused.LimbMeanDegrees / result.Ideal.LimbMeanDegrees, "0.000")} the ideal " +
                              "(inverse-variance fusion with the simulator's known noise, true poses, clocks and labels)");
            foreach (var c in rig.Calibrations)
            {
                var cal = c.Calibration;
                context.WriteLine($"calibration {RigEvaluator.Name(c.Sensor)}: error {EvaluateCommand.N(c.RotationErrorDegrees, "0.00")}°, " +
                                  $"{EvaluateCommand.N(100 * c.PositionErrorMetres, "0.00")} cm; estimated {Describe(cal.Result.Transform)}, " +
                                  $"{cal.Result.Quality}, residual RMS {EvaluateCommand.N(1000 * cal.Result.RmsResidual, "0.0")} mm");
                context.WriteLine($"clock {RigEvaluator.Name(c.Sensor)}:       error {EvaluateCommand.N(c.ClockErrorMilliseconds, "0.000")} ms; estimated " +
                                  $"{ClockOption.Describe(cal.Clock)}, {(cal.Estimate != null ? ClockOption.Describe(cal.Estimate) : "given")}");
            }
            context.WriteLine($"wrote {Path.GetFullPath(plotPath)}");
            return 0;
        }

        /// <summary>Sensor <paramref name="k"/> of <paramref name="n"/>, k·360/n degrees round the performer (who
        /// stands <paramref name="distance"/> in front of A) at the same distance and height, looking at them.</summary>
        internal static RigidPose AroundThePerformer(int k, int n, float distance)
        {
            float angle = 2f * MathF.PI * k / n;
            var turn = Quaternion.CreateFromAxisAngle(Vector3.UnitY, angle);
            var position = new Vector3(0f, 0f, distance) + Vector3.Transform(new Vector3(0f, 0f, -distance), turn);
            return new RigidPose(position, turn);
        }

        private static RigidPose ParsePose(string text)
        {
            var parts = text.Split(',');
            var v = new float[4];
            if (parts.Length != 4)
                throw new CliException($"--pose is x,y,z,yawDeg (four numbers), not '{text}'", CliException.BadUsage);
            for (int i = 0; i < 4; i++)
                if (!float.TryParse(parts[i].Trim(), NumberStyles.Float, CultureInfo.InvariantCulture, out v[i]) || !(Math.Abs(v[i]) <= 1000f))
                    throw new CliException($"--pose '{text}': '{parts[i]}' is not a number within ±1000 (x,y,z in metres, yaw in degrees)", CliException.BadUsage);
            return new RigidPose(new Vector3(v[0], v[1], v[2]), Quaternion.CreateFromAxisAngle(Vector3.UnitY, v[3] * MathF.PI / 180f));
        }

        private static double Number(string option, string text, double limit)
        {
            if (double.TryParse(text, NumberStyles.Float, CultureInfo.InvariantCulture, out double v) && Math.Abs(v) <= limit)
                return v;
            throw new CliException($"{option} '{text}' is not a number within ±{limit.ToString(CultureInfo.InvariantCulture)}", CliException.BadUsage);
        }

        private static void CheckCount(string option, int given, int others)
        {
            if (given != 0 && given != others)
                throw new CliException($"{option} is given {given} times: give it once for each sensor after A ({others}), or not at all",
                    CliException.BadUsage);
        }

        /// <summary>"at 0.000, 0.000, 5.000 m, yaw 180.0°".</summary>
        private static string Describe(RigidPose pose)
        {
            var inv = CultureInfo.InvariantCulture;
            CalibrateCommand.YawPitchRoll(pose.Rotation, out double yaw, out _, out _);
            var p = pose.Position;
            return $"at {(p.X + 0f).ToString("0.000", inv)}, {(p.Y + 0f).ToString("0.000", inv)}, {(p.Z + 0f).ToString("0.000", inv)} m, " +
                   $"yaw {(yaw + 0.0).ToString("0.0", inv)}°";
        }

        private static string ToJson(EvaluateCommand.Options o, string motion, string avatar, float noiseCm, RigEvaluator rig,
            RigEvaluationResult result, string plot)
        {
            var stream = new MemoryStream();
            using (var w = new Utf8JsonWriter(stream, new JsonWriterOptions { Indented = true }))
            {
                w.WriteStartObject();
                w.WriteString("motion", motion);
                w.WriteString("avatar", avatar);
                w.WriteNumber("sensors", o.Sensors);
                w.WriteNumber("noiseCm", noiseCm);
                w.WriteNumber("noiseSide", o.SideNoise);
                w.WriteNumber("noiseBack", o.BackNoise);
                w.WriteNumber("distanceMetres", o.Distance);
                w.WriteNumber("seed", o.Seed);
                w.WriteBoolean("backfacing", o.Backfacing);
                w.WriteBoolean("live", o.Live);
                w.WriteString("filter", o.Filter.ToLowerInvariant());
                w.WriteString("policy", o.Policy);
                w.WriteNumber("fusedFrames", rig.Fusion.Recording.Frames.Count);
                w.WriteString("plot", plot);
                w.WriteStartArray("results");
                for (int k = 0; k < result.Sensors.Count; k++)
                    Result(w, result.Sensors[k], RigEvaluator.Name(k), rig.Runs[k]);
                Result(w, result.Fused, "fused", null);
                Result(w, result.Ideal, "ideal", null);
                w.WriteEndArray();
                EvaluateCommand.Number(w, "fusedOverBetterSensor", result.Fused.LimbMeanDegrees / result.BetterSensorLimbMeanDegrees);
                EvaluateCommand.Number(w, "fusedOverIdeal", result.Fused.LimbMeanDegrees / result.Ideal.LimbMeanDegrees);
                w.WriteStartArray("calibrations");
                foreach (var c in rig.Calibrations)
                {
                    var cal = c.Calibration;
                    w.WriteStartObject();
                    w.WriteString("sensor", RigEvaluator.Name(c.Sensor));
                    Pose(w, "truePose", c.TruePose);
                    Pose(w, "estimatedPose", cal.Result.Transform);
                    EvaluateCommand.Number(w, "rotationErrorDegrees", c.RotationErrorDegrees);
                    EvaluateCommand.Number(w, "positionErrorCm", 100 * c.PositionErrorMetres);
                    w.WriteString("quality", cal.Result.Quality.ToString());
                    EvaluateCommand.Number(w, "residualRmsMm", 1000 * cal.Result.RmsResidual);
                    w.WriteStartObject("clock");
                    EvaluateCommand.Number(w, "trueOffsetMs", c.TrueClock.OffsetTicks / 10_000.0);
                    EvaluateCommand.Number(w, "estimatedOffsetMs", cal.Clock.OffsetTicks / 10_000.0);
                    EvaluateCommand.Number(w, "trueDriftPpm", c.TrueClock.DriftPpm);
                    EvaluateCommand.Number(w, "estimatedDriftPpm", cal.Clock.DriftPpm);
                    EvaluateCommand.Number(w, "errorMs", c.ClockErrorMilliseconds);
                    EvaluateCommand.Number(w, "score", cal.Estimate?.Score ?? double.NaN);
                    w.WriteEndObject();
                    w.WriteEndObject();
                }
                w.WriteEndArray();
                w.WriteEndObject();
            }
            return Encoding.UTF8.GetString(stream.ToArray()) + "\n";
        }

        private static void Result(Utf8JsonWriter w, EvaluationResult r, string label, SimulatedRecording? run)
        {
            w.WriteStartObject();
            w.WriteString("label", label);
            if (run != null)
            {
                w.WriteNumber("framesDelivered", run.Recording.Frames.Count);
                w.WriteNumber("framesDropped", run.DroppedFrames);
            }
            EvaluateCommand.WriteResult(w, r);
            w.WriteEndObject();
        }

        private static void Pose(Utf8JsonWriter w, string name, RigidPose pose)
        {
            CalibrateCommand.YawPitchRoll(pose.Rotation, out double yaw, out double pitch, out double roll);
            w.WriteStartObject(name);
            EvaluateCommand.Number(w, "x", pose.Position.X);
            EvaluateCommand.Number(w, "y", pose.Position.Y);
            EvaluateCommand.Number(w, "z", pose.Position.Z);
            EvaluateCommand.Number(w, "yawDegrees", yaw);
            EvaluateCommand.Number(w, "pitchDegrees", pitch);
            EvaluateCommand.Number(w, "rollDegrees", roll);
            w.WriteEndObject();
        }
    }
}
