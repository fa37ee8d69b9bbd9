// The hub's real fuser: every sensor's recent frames on the reference clock (fixed clocks from the
// options, else the push round-trip estimates), sampled at each reference frame's instant as
// AlignedStream does offline, and merged by the core's SensorFusion with the rig's sensor poses.
// Without a rig only the reference sensor is used (pass-through), and Name says so.
using System;
using System.Collections.Generic;

namespace KinectMocap.Hub
{
    internal sealed class CoreFuser : IFrameFuser
    {
        private readonly string? _referenceName;
        private readonly IReadOnlyDictionary<string, ClockModel> _fixedClocks;
        private readonly long _maxWaitTicks;
        private readonly int _history;
        private readonly FusionPolicy _policy;
        private readonly SensorTimeline?[] _timelines = new SensorTimeline?[SensorFusion.MaxSensors];
        private readonly Queue<(long Timestamp, long Arrival)> _pending = new Queue<(long, long)>();
        private readonly List<BodyFrame?> _frames = new List<BodyFrame?>();
        // Per rig sensor, the kept frame its sample was read from and the sample's share of that frame's noise
        // variance: fusion's measured-noise weights measure on the recorded frames (a blend hides part of the noise).
        private readonly List<BodyFrame?> _recorded = new List<BodyFrame?>();
        private readonly List<float> _blends = new List<float>();
        private readonly FusedFrame _fused = new FusedFrame(JointSets.KinectV2);
        private SensorFusion? _fusion;
        private RigCalibration? _rig;

        /// <param name="rig">Sensor poses by hub sensor id; null to fuse the reference sensor alone.</param>
        /// <param name="fixedClocks">Clock models against the reference by sensor name, used instead of the
        /// push round-trip estimate (a clock known from elsewhere, or a test's truth).</param>
        /// <param name="maxWaitTicks">How long a reference frame waits for the other sensors (hub clock ticks).</param>
        /// <param name="historyFrames">Frames kept per sensor (fusion needs a few; calibration a window of seconds).</param>
        public CoreFuser(string? referenceName, RigCalibration? rig, FusionPolicy policy = FusionPolicy.Weighted,
            IReadOnlyDictionary<string, ClockModel>? fixedClocks = null, long maxWaitTicks = 1_000_000, int historyFrames = 600)
        {
            _referenceName = referenceName;
            _policy = policy;
            _fixedClocks = fixedClocks ?? new Dictionary<string, ClockModel>();
            _maxWaitTicks = maxWaitTicks;
            _history = historyFrames;
            ApplyRig(rig);
        }

        public string Name => _rig == null
            ? "fusion (no rig: reference sensor only, pass-through; start with --rig or calibrate)"
            : $"fusion ({(_policy == FusionPolicy.Weighted ? "weighted" : "face vote")}, rig of {_rig.Sensors.Count} sensors)";

        public int ReferenceSensor { get; private set; } = -1;

        /// <summary>Sensor poses in use, or null. Under the fusion lock.</summary>
        public RigCalibration? Rig => _rig;

        /// <summary>Uses <paramref name="rig"/>'s poses from the next frame on; null fuses the reference alone.</summary>
        public void ApplyRig(RigCalibration? rig)
        {
            _rig = rig;
            _fusion = null;
            if (rig == null)
                return;
            int count = 1;
            foreach (var s in rig.Sensors)
                count = Math.Max(count, s.SensorId + 1);
            count = Math.Max(count, rig.ReferenceSensorId + 1);
            var poses = new RigidPose[Math.Min(count, SensorFusion.MaxSensors)];
            for (int k = 0; k < poses.Length; k++)
                poses[k] = rig.Find(k)?.Pose ?? RigidPose.Identity;
            _fusion = new SensorFusion(poses, _policy);
            _frames.Clear();
            _recorded.Clear();
            _blends.Clear();
            for (int k = 0; k < poses.Length; k++)
            {
                _frames.Add(null);
                _recorded.Add(null);
                _blends.Add(1f);
            }
        }

        /// <summary>The kept frames of a sensor, or null. Under the fusion lock.</summary>
        public SensorTimeline? Timeline(int sensorId) => sensorId >= 0 && sensorId < _timelines.Length ? _timelines[sensorId] : null;

        public void Add(HubSensor sensor, BodyFrame frame, long hubReceiveTime)
        {
            if (ReferenceSensor < 0 && (_referenceName == null || string.Equals(_referenceName, sensor.Name, StringComparison.Ordinal)))
                ReferenceSensor = sensor.Id;
            if (sensor.Id >= _timelines.Length)
                return;
            var timeline = _timelines[sensor.Id];
            if (timeline == null || timeline.Name != sensor.Name || timeline.Recording.JointSet != sensor.JointSet)
            {
                var hello = sensor.Hello.NominalRate;
                timeline = new SensorTimeline(sensor.Id, sensor.Name, sensor.JointSet, new FrameRate(hello.Numerator, hello.Denominator), _history);
                _timelines[sensor.Id] = timeline;
            }
            timeline.HubOffset = sensor.Clock.Offset;
            timeline.Add(frame, hubReceiveTime);
            if (sensor.Id == ReferenceSensor)
                _pending.Enqueue((frame.Timestamp, hubReceiveTime));
            else
                timeline.SetClock(ClockOf(timeline));
        }

        /// <summary>The sensor's clock against the reference: sensor = reference + (hub-ref offset - hub-sensor offset).</summary>
        public ClockModel ClockOf(SensorTimeline timeline)
        {
            if (timeline.Id == ReferenceSensor)
                return ClockModel.Identity;
            if (_fixedClocks.TryGetValue(timeline.Name, out var given))
                return given;
            var reference = Timeline(ReferenceSensor);
            return reference == null ? ClockModel.Identity : ClockModel.FromOffset(reference.HubOffset - timeline.HubOffset);
        }

        public bool TryTake(long hubNow, FusedOutput output)
        {
            if (_pending.Count == 0)
                return false;
            var reference = Timeline(ReferenceSensor);
            if (reference == null)
            {
                _pending.Clear();
                return false;
            }
            var (t, arrival) = _pending.Peek();
            if (_fusion == null || ReferenceSensor >= _frames.Count)
            {
                _pending.Dequeue();
                return PassThrough(reference, t, output);
            }
            bool late = hubNow - arrival > _maxWaitTicks;
            for (int k = 0; k < _frames.Count && !late; k++)
            {
                var other = _timelines[k];
                if (k == ReferenceSensor)
                    continue;
                // A rig sensor that has sent nothing yet is waited for up to the wait (so a session's first
                // frames fuse what is there, as offline); one that has is waited for until a frame at or after t
                // is here, unless it has been silent past the wait.
                if (other == null || other.Recording.Frames.Count == 0)
                    return false;
                if (other.NewestReference < t && hubNow - other.LastArrival <= _maxWaitTicks)
                    return false;
            }
            _pending.Dequeue();
            for (int k = 0; k < _frames.Count; k++)
            {
                var timeline = _timelines[k];
                bool sampled = timeline != null && timeline.TrySample(t);
                _frames[k] = sampled ? timeline!.Storage : null;
                _recorded[k] = sampled ? timeline!.Recorded : null;
                _blends[k] = sampled ? timeline!.BlendVariance : 1f;
            }
            _fusion.Fuse(_frames, _recorded, _blends, t, _fused);
            var into = output.Frame;
            into.CopyFrom(_fused.Frame);
            into.SensorId = ReferenceSensor;
            Array.Clear(output.JointContributors, 0, output.JointContributors.Length);
            int joints = into.JointSet.Count;
            for (int b = 0; b < into.BodyCount; b++)
                for (int j = 0; j < joints; j++)
                    output.JointContributors[b * Body.MaxJoints + j] = _fused.JointContributors(b, j);
            output.Contributors = _fused.FrameContributors;
            return true;
        }

        /// <summary>The reference frame stamped t, unchanged, credited to the reference sensor.</summary>
        private bool PassThrough(SensorTimeline reference, long t, FusedOutput output)
        {
            var frames = reference.Recording.Frames;
            BodyFrame? frame = null;
            for (int i = frames.Count - 1; i >= 0 && frame == null; i--)
                if (frames[i].Timestamp == t)
                    frame = frames[i];
            if (frame == null)
                return false;
            output.SetFromOneSensor(frame, reference.Id);
            return true;
        }

        public void Reset(HubSensor sensor)
        {
            if (sensor.Id < _timelines.Length)
                _timelines[sensor.Id]?.Clear();
            if (sensor.Id == ReferenceSensor)
                _pending.Clear();
            _fusion?.Reset();
        }
    }
}
