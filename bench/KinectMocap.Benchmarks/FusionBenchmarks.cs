// Fusing one instant of two sensors: dotnet run -c Release --project bench/KinectMocap.Benchmarks -- --filter '*FusionBenchmarks*'
// One operation is one SensorFusion.Fuse call (weighted policy); the target is 10 µs for six bodies per sensor.
using System;
using System.Numerics;
using BenchmarkDotNet.Attributes;

namespace KinectMocap.Benchmarks
{
    [ShortRunJob]
    [MemoryDiagnoser]
    public class FusionBenchmarks
    {
        /// <summary>Consecutive 30 Hz instants of the turn in the sequence (2.1 s), played forward then backward.</summary>
        public const int Instants = 64;

        /// <summary>Where in the 6 s turn the sequence starts: the fast middle, where sensor A loses the face to B.</summary>
        private const int FirstInstant = 60;

        private readonly BodyFrame?[][] _sequence = new BodyFrame?[Instants][];
        private readonly BodyFrame?[] _static = new BodyFrame?[2];
        private readonly FusedFrame _output = new FusedFrame();
        private SensorFusion? _fusion;
        private SensorFusion? _staticFusion;
        private int _next;
        private int _direction = 1;

        /// <summary>People in view of both sensors (Kinect v2 tracks up to six).</summary>
        [Params(1, 6)]
        public int Bodies { get; set; }

        /// <summary>With the bone-length stabilizer (the default) or without, to show its share.</summary>
        [Params(true, false)]
        public bool Stabilize { get; set; }

        [GlobalSetup]
        public void Setup()
        {
            // A simulated turn seen from the front and from behind (the sensor model's default noise, occlusion,
            // back-view label swap and face detection; no dropped frames). Person b is a run of its own with
            // its own seeds, so every person's noise differs, standing 0.8 m from the next along the room's
            // x axis and a few centimetres off the line.
            var behind = new RigidPose(new Vector3(0f, 0f, 5f), Quaternion.CreateFromAxisAngle(Vector3.UnitY, MathF.PI));
            var poses = new[] { RigidPose.Identity, behind };
            var motion = new ProceduralMotion(Mannequin.Create(), ProceduralClip.Turn);
            for (int i = 0; i < Instants; i++)
                _sequence[i] = new BodyFrame?[] { new BodyFrame { SensorId = 0 }, new BodyFrame { SensorId = 1 } };
            for (int b = 0; b < Bodies; b++)
            {
                var sensors = new[] { new SimulatedSensor(0, poses[0], 1 + 10 * b), new SimulatedSensor(1, poses[1], 2 + 10 * b) };
                foreach (var s in sensors)
                    s.Settings.DropRate = 0f;
                var runs = new SensorSimulator(motion) { RecordAvatarTransforms = false }
                    .Simulate((FirstInstant + Instants) / 30.0, sensors);
                var room = new Vector3(0.8f * (b - 2.5f), 0.01f * (b % 3), 0.04f * ((b * 7) % 5 - 2));
                for (int k = 0; k < 2; k++)
                {
                    var frames = runs[k].Recording.Frames;
                    var shift = sensors[k].Pose.InverseTransformDirection(room);
                    for (int i = 0; i < Instants; i++)
                    {
                        var source = frames[FirstInstant + i];
                        if (source.BodyCount != 1 || !source.Bodies[0].IsTracked)
                            throw new InvalidOperationException($"sensor {k} lost the performer at instant {i}");
                        var frame = _sequence[i][k]!;
                        frame.Timestamp = source.Timestamp;
                        frame.FloorPlane = source.FloorPlane;
                        var body = frame.AddBody();
                        body.CopyFrom(source.Bodies[0]);
                        body.TrackingId = 1000UL * (ulong)(k + 1) + (ulong)b;
                        for (int j = 0; j < 25; j++)
                            body.Positions[j] += shift;
                    }
                }
            }
            // The old static scene: one instant (the sequence's first) fused again and again, so no bone length
            // moves after the first call.
            _static[0] = _sequence[0][0];
            _static[1] = _sequence[0][1];

            var settings = new FusionSettings { StabilizeBoneLengths = Stabilize };
            _fusion = new SensorFusion(poses, FusionPolicy.Weighted, settings);
            _staticFusion = new SensorFusion(poses, FusionPolicy.Weighted, settings);
            // Past the bone-length medians' 61-frame windows, so the steady state is measured.
            for (int i = 0; i < 4 * Instants; i++)
            {
                Fuse();
                FuseStatic();
            }
        }

        /// <summary>The sequence, one instant per call: 0, 1, ..., 63, 62, ..., 1, 0, 1, ... (a loop without a jump).</summary>
        [Benchmark]
        public int Fuse()
        {
            var frames = _sequence[_next];
            if (_next + _direction < 0 || _next + _direction >= Instants)
                _direction = -_direction;
            _next += _direction;
            _fusion!.Fuse(frames, 0, _output);
            return _output.Frame.BodyCount;
        }

        /// <summary>The same instant every call: cheaper than real data (the medians' samples never move).</summary>
        [Benchmark]
        public int FuseStatic()
        {
            _staticFusion!.Fuse(_static, 0, _output);
            return _output.Frame.BodyCount;
        }
    }
}
