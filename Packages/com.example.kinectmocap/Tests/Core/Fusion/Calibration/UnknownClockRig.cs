// Sensors round one performance with clocks 0.5 s apart (B 0.5 s ahead, C 1 s) and nobody told, as
// `evaluate --sensors N` films them: for the tests of calibration with the clock estimated from the motion.
using System;
using System.Collections.Generic;
using System.Numerics;

namespace KinectMocap.Tests
{
    internal static class UnknownClockRig
    {
        public const long StepTicks = 5_000_000;

        /// <summary>A procedural clip by its enum name, or "cmu" for CMU 131_01 (walking, from the shared data).</summary>
        public static IMotion Motion(string clip)
        {
            if (clip != "cmu")
                return new ProceduralMotion(Mannequin.Create(), (ProceduralClip)Enum.Parse(typeof(ProceduralClip), clip));
            var document = BvhReader.Read(SharedData.Require("bvh/cmu/131_01.bvh"));
            document.UnitScale = BvhDocument.CmuUnitScale;
            return new BvhMotion(document, null, startAtOrigin: true);
        }

        /// <summary>2.5 m from the performer (who stands 2.5 m in front of A) at <paramref name="degrees"/> round them, looking at them.</summary>
        public static RigidPose Around(float degrees)
        {
            var turn = Quaternion.CreateFromAxisAngle(Vector3.UnitY, degrees * MathF.PI / 180f);
            return new RigidPose(new Vector3(0f, 0f, 2.5f) + Vector3.Transform(new Vector3(0f, 0f, -2.5f), turn), turn);
        }

        /// <summary>White noise of 1.5 cm at 2.5 m, times <paramref name="side"/> side-on and <paramref name="back"/> from behind.</summary>
        public static KinectV2SensorSettings Noise(float side, float back) => new KinectV2SensorSettings
        {
            NoiseModel = SensorNoiseModel.White,
            NoiseSigma = 0.015f,
            NoiseReferenceDistance = 2.5f,
            SideNoiseScale = side,
            BackNoiseScale = back,
        };

        /// <summary>A at the origin, then a sensor at each of <paramref name="degrees"/>; sensor k's clock reads k · 0.5 s
        /// ahead and k/(n) of a frame out of phase. 12 s of a looping clip, all of a BVH.</summary>
        public static IReadOnlyList<SimulatedRecording> Film(string clip, int seed, float side, float back, params float[] degrees)
        {
            var motion = Motion(clip);
            double seconds = motion.IsLooping ? Math.Max(motion.Duration, 12.0) : motion.Duration;
            var facing = -Vector3.UnitZ;
            var simulator = new SensorSimulator(motion)
            {
                PerformerPosition = ClipEvaluator.Placement(motion, facing, 2.5f, seconds),
                PerformerFacing = facing,
                RecordAvatarTransforms = false,
            };
            var a = SensorSimulator.DefaultSensor(seed);
            a.Settings = Noise(side, back);
            var sensors = new List<SimulatedSensor> { a };
            for (int k = 1; k <= degrees.Length; k++)
                sensors.Add(new SimulatedSensor(k, Around(degrees[k - 1]), seed + k)
                {
                    Settings = Noise(side, back),
                    ClockOffsetTicks = StepTicks * k,
                    PhaseTicks = FrameRate.Kinect30.TicksOfFrame(1) * k / (degrees.Length + 1),
                });
            return simulator.Simulate(seconds, sensors);
        }

        public static double Degrees(CalibrationResult r, SimulatedRecording b) =>
            Rotations.Angle(r.Transform.Rotation, b.Sensor.Pose.Rotation) * 180.0 / Math.PI;

        public static double Metres(CalibrationResult r, SimulatedRecording b) => (r.Transform.Position - b.Sensor.Pose.Position).Length();

        public static double ClockErrorMs(ClockedCalibration c, SimulatedRecording b) => (c.Clock.OffsetTicks - b.Sensor.ClockOffsetTicks) / 1e4;
    }
}
