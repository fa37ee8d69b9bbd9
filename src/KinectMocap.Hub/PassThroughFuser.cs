// The stand-in fuser: forwards the reference sensor's frames (the named one, else the first sensor to
// push) as the fused stream, each tracked or inferred joint credited to that sensor.
using System;

namespace KinectMocap.Hub
{
    internal sealed class PassThroughFuser : IFrameFuser
    {
        private readonly string? _referenceName;

        public PassThroughFuser(string? referenceName)
        {
            _referenceName = referenceName;
        }

        public string Name => "pass-through";

        /// <summary>The sensor followed, or -1 before the first frame.</summary>
        public int ReferenceSensor { get; private set; } = -1;

        private readonly BodyFrame _pending = new BodyFrame();
        private bool _hasPending;

        public void Add(HubSensor sensor, BodyFrame frame, long hubReceiveTime)
        {
            if (ReferenceSensor < 0 && (_referenceName == null || string.Equals(_referenceName, sensor.Name, StringComparison.Ordinal)))
                ReferenceSensor = sensor.Id;
            if (sensor.Id != ReferenceSensor)
                return;
            _pending.CopyFrom(frame);
            _hasPending = true;
        }

        public bool TryTake(long hubNow, FusedOutput output)
        {
            if (!_hasPending)
                return false;
            _hasPending = false;
            output.SetFromOneSensor(_pending, ReferenceSensor);
            return true;
        }

        public void Reset(HubSensor sensor)
        {
        }
    }
}
