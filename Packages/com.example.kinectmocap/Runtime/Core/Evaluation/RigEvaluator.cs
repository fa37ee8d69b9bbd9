// The measuring stick for several sensors: film one motion with sensor A and others, calibrate each against A
// with the clocks unknown, fuse, bake, and score every stage against the truth and against the ideal fusion.
using System;
using System.Collections.Generic;

namespace KinectMocap
{
    /// <summary>Sensor A stands at the room's origin with its clock at room time (so A's capture space and clock
    /// are the reference's, and the performer is placed as <see cref="ClipEvaluator"/> places them); the other
    /// sensors stand where their <see cref="SimulatedSensor.Pose"/> says, in A's space, with their own clocks.
    /// Construction simulates every sensor, calibrates each other sensor against A from the motion alone
    /// (<see cref="ClockedCalibration.Estimated"/>: pose and clock unknown), fuses them with the calibrated poses
    /// and estimated clocks onto A's frame grid (<see cref="RecordingFusion"/>) and builds the ideal
    /// inverse-variance fusion from the simulator's known noise, true poses, clocks and labels
    /// (<see cref="IdealFusion"/>); <see cref="Evaluate"/> bakes and scores. A sensor alone is scored in its own
    /// capture space and clock against the truth as it saw it: the same directions as its bake moved rigidly
    /// into A's space against the truth there. The fused and ideal takes are scored against the truth in A's
    /// space on A's grid (a noise-free, drop-free sensor at A's pose and phase). Offline; allocates.</summary>
    public sealed class RigEvaluator
    {
        /// <summary>Looping clips are filmed for at least this long, seconds: calibration and the clock estimate
        /// want 10 s or more of motion.</summary>
        public const double MinLoopSeconds = 12.0;

        private readonly ClipEvaluator[] _single;
        private readonly ClipEvaluator _reference;

        /// <summary><paramref name="settings"/>: sensor A's noise (<see cref="EvaluationSettings.Sensor"/>, the white
        /// model for the ideal to be meaningful), the performer's distance from A, A's seed, facing;
        /// <paramref name="others"/>: sensors B, C, ... with their poses in A's space, clocks, seeds and settings.
        /// <paramref name="fusion"/>: the weighted policy's settings (null: defaults).
        /// Throws InvalidOperationException when a sensor sees nothing or a calibration is refused.</summary>
        public RigEvaluator(IMotion motion, EvaluationSettings settings, IReadOnlyList<SimulatedSensor> others, FusionPolicy policy = FusionPolicy.Weighted,
            FusionSettings? fusion = null)
        {
            Motion = motion ?? throw new ArgumentNullException(nameof(motion));
            Settings = settings ?? throw new ArgumentNullException(nameof(settings));
            if (others == null || others.Count == 0)
                throw new ArgumentException("at least one sensor besides A is needed", nameof(others));
            if (!(settings.Distance >= 0.5f && settings.Distance <= 4.5f))
                throw new ArgumentOutOfRangeException(nameof(settings), settings.Distance, "EvaluationSettings.Distance is 0.5 to 4.5 m (the Kinect v2 tracking range)");
            double seconds = settings.Seconds ?? (motion.IsLooping ? Math.Max(motion.Duration, MinLoopSeconds) : motion.Duration);
            if (!(seconds > 0.0) || double.IsInfinity(seconds))
                throw new ArgumentOutOfRangeException(nameof(settings), seconds, "the motion to evaluate must last more than 0 s");
            var facing = settings.Backfacing ? System.Numerics.Vector3.UnitZ : -System.Numerics.Vector3.UnitZ;
            var simulator = new SensorSimulator(motion)
            {
                PerformerPosition = ClipEvaluator.Placement(motion, facing, settings.Distance, seconds),
                PerformerFacing = facing,
                RecordAvatarTransforms = true,
            };
            var a = SensorSimulator.DefaultSensor(settings.Seed);
            a.Settings = settings.Sensor ?? throw new ArgumentException("EvaluationSettings.Sensor is null", nameof(settings));
            var sensors = new List<SimulatedSensor> { a };
            sensors.AddRange(others);
            var truth = new SimulatedSensor(sensors.Count, RigidPose.Identity, 0) { Settings = NoiseFree(a.Settings) };
            var all = new List<SimulatedSensor>(sensors) { truth };
            var runs = simulator.Simulate(seconds, all);
            int n = sensors.Count;
            Runs = new List<SimulatedRecording>(runs).GetRange(0, n);
            var referenceRun = runs[n];

            _single = new ClipEvaluator[n];
            for (int k = 0; k < n; k++)
            {
                if (Runs[k].Recording.Frames.Count == 0 || !Tracks(Runs[k].Recording))
                    throw new InvalidOperationException($"simulated sensor {k} ({Name(k)}) tracked no frame of the motion");
                _single[k] = new ClipEvaluator(motion, Runs[k], simulator.FloorHeight);
            }
            _reference = new ClipEvaluator(motion, referenceRun, simulator.FloorHeight);

            var recordings = new List<BodyRecording>();
            var poses = new List<RigidPose> { RigidPose.Identity };
            var clocks = new List<ClockModel> { ClockModel.Identity };
            var truePoses = new List<RigidPose> { RigidPose.Identity };
            var trueClocks = new List<ClockModel> { ClockModel.Identity };
            var noise = new List<KinectV2SensorSettings>();
            var errors = new List<RigSensorError>();
            foreach (var run in Runs)
            {
                recordings.Add(run.Recording);
                noise.Add(run.Sensor.Settings);
            }
            long span = referenceRun.Truth[referenceRun.Truth.Count - 1].NominalTimestamp - referenceRun.Truth[0].NominalTimestamp;
            for (int k = 1; k < n; k++)
            {
                var sensor = sensors[k];
                var trueClock = new ClockModel(sensor.ClockOffsetTicks, sensor.ClockRate);
                ClockedCalibration calibration;
                try
                {
                    calibration = ClockedCalibration.Estimated(recordings[0], recordings[k]);
                }
                catch (MocapFormatException e)
                {
                    throw new InvalidOperationException($"sensor {Name(k)}: the clock could not be estimated: {e.Message}", e);
                }
                if (!calibration.Result.Success)
                    throw new InvalidOperationException($"sensor {Name(k)}: calibration refused ({calibration.Result.Failure}): {calibration.Result.Message}");
                poses.Add(calibration.Result.Transform);
                clocks.Add(calibration.Clock);
                truePoses.Add(sensor.Pose);
                trueClocks.Add(trueClock);
                errors.Add(new RigSensorError(k, sensor.Pose, trueClock, calibration, span));
            }
            Calibrations = errors;
            long start = truth.NominalTimestamp(0);
            Fusion = RecordingFusion.Run(recordings, poses, clocks, policy, fusion, start);
            if (Fusion.Recording.Frames.Count == 0)
                throw new InvalidOperationException("the sensors share no instant to fuse");
            IdealRecording = IdealFusion.Fuse(referenceRun.Truth, recordings, truePoses, trueClocks, noise, a.Rate);
        }

        public IMotion Motion { get; }

        public EvaluationSettings Settings { get; }

        /// <summary>What each sensor delivered (A first), with its truth in its own capture space.</summary>
        public IReadOnlyList<SimulatedRecording> Runs { get; }

        /// <summary>Each other sensor's calibration against A and its error (B first).</summary>
        public IReadOnlyList<RigSensorError> Calibrations { get; }

        /// <summary>The fused recording, in A's capture space and clock.</summary>
        public FusionRun Fusion { get; }

        /// <summary>The ideal fusion, in A's capture space and clock.</summary>
        public BodyRecording IdealRecording { get; }

        /// <summary>"A", "B", ... for sensor <paramref name="index"/>.</summary>
        public static string Name(int index) => index < 26 ? ((char)('A' + index)).ToString() : index.ToString(System.Globalization.CultureInfo.InvariantCulture);

        /// <summary>Bakes each sensor alone, the fused and the ideal recording with <paramref name="bake"/> and scores them.</summary>
        public RigEvaluationResult Evaluate(AvatarDefinition avatar, BakeSettings bake, bool live)
        {
            var singles = new List<EvaluationResult>();
            for (int k = 0; k < _single.Length; k++)
                singles.Add(_single[k].Evaluate(avatar, bake, live, $"sensor {Name(k)}"));
            // Fusion has undone each sensor's back-view label swap in the reference space; the single-sensor
            // turn-around correction (which assumes a person first seen faces their sensor and follows the
            // heading from there) only has mistakes to add to a fused take.
            var merged = bake.Copy();
            merged.CorrectTurnAround = false;
            var fused = _reference.Evaluate(Fusion.Recording, avatar, merged, live, "fused");
            var ideal = _reference.Evaluate(IdealRecording, avatar, merged, live, "ideal");
            return new RigEvaluationResult(singles, fused, ideal);
        }

        private static bool Tracks(BodyRecording recording)
        {
            foreach (var frame in recording.Frames)
                if (frame.BodyCount > 0)
                    return true;
            return false;
        }

        /// <summary>A's settings without noise, drops or timestamp jitter: the sensor whose truth is the reference.</summary>
        private static KinectV2SensorSettings NoiseFree(KinectV2SensorSettings s) =>
            new KinectV2SensorSettings
            {
                MinDepth = s.MinDepth,
                MaxDepth = s.MaxDepth,
                HorizontalFieldOfView = s.HorizontalFieldOfView,
                VerticalFieldOfView = s.VerticalFieldOfView,
                NoiseModel = SensorNoiseModel.White,
                NoiseSigma = 0f,
                DropRate = 0f,
                TimestampJitter = 0f,
            };
    }
}
