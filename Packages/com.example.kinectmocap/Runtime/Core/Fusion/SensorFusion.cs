// Merges one frame per sensor into one frame in the reference space, by the weighted policy or by
// MotionCatcher's face vote; the step every multi-sensor path (hub, offline `fuse`) runs.
using System;
using System.Collections.Generic;

namespace KinectMocap
{
    /// <summary>Sensor k's capture space maps into the reference space by its pose (sensor 0 is the reference,
    /// usually at <see cref="RigidPose.Identity"/>). Frames must already be aligned to one instant
    /// (<see cref="AlignedStream"/>). A pure step with state (facing, face votes, bone lengths): call
    /// <see cref="Fuse"/> once per instant in time order. Allocation-free after the first frames; not
    /// thread-safe.</summary>
    public sealed class SensorFusion
    {
        /// <summary>Contributor masks are 32-bit.</summary>
        public const int MaxSensors = 32;

        private readonly RigidPose[] _poses;
        private readonly FusionSettings _settings;
        private readonly WeightedFusion? _weighted;
        private readonly FaceVote? _vote;

        public SensorFusion(IReadOnlyList<RigidPose> sensorPoses, FusionPolicy policy = FusionPolicy.Weighted, FusionSettings? settings = null)
        {
            if (sensorPoses == null)
                throw new ArgumentNullException(nameof(sensorPoses));
            if (sensorPoses.Count < 1 || sensorPoses.Count > MaxSensors)
                throw new ArgumentException($"fusion takes 1 to {MaxSensors} sensors, not {sensorPoses.Count}", nameof(sensorPoses));
            _poses = new RigidPose[sensorPoses.Count];
            for (int k = 0; k < _poses.Length; k++)
            {
                var pose = sensorPoses[k];
                if (!Rotations.IsFinite(pose.Position) || !Rotations.IsFinite(pose.Rotation) || !(pose.Rotation.LengthSquared() > 0.5f))
                    throw new ArgumentException($"sensor {k}'s pose needs a finite position and a unit rotation", nameof(sensorPoses));
                _poses[k] = pose;
            }
            _settings = (settings ?? new FusionSettings()).Validated();
            Policy = policy;
            if (policy == FusionPolicy.Weighted)
                _weighted = new WeightedFusion(_poses, _settings);
            else if (policy == FusionPolicy.FaceVote)
                _vote = new FaceVote(_poses.Length, _settings.FaceVoteWindow);
            else
                throw new ArgumentOutOfRangeException(nameof(policy), policy, "unknown fusion policy");
        }

        public FusionPolicy Policy { get; }

        public int SensorCount => _poses.Length;

        /// <summary>Sensor <paramref name="sensor"/>'s capture space in the reference space.</summary>
        public RigidPose PoseOf(int sensor) => _poses[sensor];

        /// <summary>Forgets every person, facing and face vote.</summary>
        public void Reset()
        {
            _weighted?.Reset();
            _vote?.Reset();
        }

        /// <summary>Fuses <paramref name="frames"/> (one per sensor in pose order, null where a sensor has nothing
        /// at this instant) into <paramref name="output"/>, stamped <paramref name="timestamp"/> (reference ticks).
        /// The weighted policy needs Kinect v2 frames; the face vote passes any joint set through.</summary>
        public void Fuse(IReadOnlyList<BodyFrame?> frames, long timestamp, FusedFrame output) => Fuse(frames, null, timestamp, output);

        /// <summary>As <see cref="Fuse(IReadOnlyList{BodyFrame}, long, FusedFrame)"/>, with each sensor's recorded
        /// frame nearest the instant (<see cref="AlignedStream.Recorded"/>; null where none), on which
        /// <see cref="FusionSettings.MeasureNoise"/> measures the noise: frames interpolated between two recorded
        /// ones look quieter than they are. <paramref name="recorded"/> null: measured on <paramref name="frames"/>.</summary>
        public void Fuse(IReadOnlyList<BodyFrame?> frames, IReadOnlyList<BodyFrame?>? recorded, long timestamp, FusedFrame output) =>
            Fuse(frames, recorded, null, timestamp, output);

        /// <summary>As <see cref="Fuse(IReadOnlyList{BodyFrame}, IReadOnlyList{BodyFrame}, long, FusedFrame)"/>, with each
        /// sensor's <see cref="AlignedStream.BlendVariance"/> for its frame (null: all 1, frames as recorded): with
        /// <see cref="FusionSettings.MeasureNoise"/> a sample blended between two frames, which keeps only part of
        /// their noise, weighs that much more.</summary>
        public void Fuse(IReadOnlyList<BodyFrame?> frames, IReadOnlyList<BodyFrame?>? recorded, IReadOnlyList<float>? blendVariances, long timestamp,
            FusedFrame output)
        {
            if (frames == null)
                throw new ArgumentNullException(nameof(frames));
            if (output == null)
                throw new ArgumentNullException(nameof(output));
            if (frames.Count != _poses.Length)
                throw new ArgumentException($"{frames.Count} frames for {_poses.Length} sensors", nameof(frames));
            if (recorded != null && recorded.Count != _poses.Length)
                throw new ArgumentException($"{recorded.Count} recorded frames for {_poses.Length} sensors", nameof(recorded));
            if (blendVariances != null && blendVariances.Count != _poses.Length)
                throw new ArgumentException($"{blendVariances.Count} blend variances for {_poses.Length} sensors", nameof(blendVariances));
            output.Clear();
            var into = output.Frame;
            into.Timestamp = timestamp;
            into.SensorId = 0;
            for (int k = 0; k < frames.Count; k++)
            {
                var frame = frames[k];
                if (frame == null)
                    continue;
                if (_weighted != null && frame.JointSet != JointSets.KinectV2)
                    throw new ArgumentException($"sensor {k}'s frame is {frame.JointSet}; weighted fusion reads Kinect v2 frames", nameof(frames));
                if (into.FloorPlane == System.Numerics.Vector4.Zero)
                    into.FloorPlane = ReferenceSpace.TransformPlane(frame.FloorPlane, _poses[k]);
            }
            if (_weighted != null)
            {
                into.JointSet = JointSets.KinectV2;
                _weighted.Fuse(frames, recorded, blendVariances, output);
                return;
            }
            int chosen = _vote!.Vote(frames);
            output.ChosenSensor = chosen;
            if (chosen < 0)
                return;
            var source = frames[chosen]!;
            into.JointSet = source.JointSet;
            into.FloorPlane = ReferenceSpace.TransformPlane(source.FloorPlane, _poses[chosen]);
            int joints = source.JointSet.Count;
            uint bit = 1u << chosen;
            for (int b = 0; b < source.BodyCount; b++)
            {
                if (!source.Bodies[b].IsTracked)
                    continue;
                int index = into.BodyCount;
                var body = into.AddBody();
                ReferenceSpace.Transform(source.Bodies[b], _poses[chosen], body, joints);
                output.AddBodyContributors(index, bit);
                for (int j = 0; j < joints; j++)
                    if (body.States[j] != JointTrackingState.NotTracked)
                        output.SetJointContributors(index, j, bit);
            }
        }
    }
}
