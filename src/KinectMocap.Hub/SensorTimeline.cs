// One sensor's recent frames as the core fuser keeps them: a rolling BodyRecording (reused frames) read
// at reference instants through an AlignedStream with the sensor's current clock model. Not thread-safe
// (the hub's fusion lock).
using System;
using System.Collections.Generic;

namespace KinectMocap.Hub
{
    internal sealed class SensorTimeline
    {
        /// <summary>A clock change smaller than this (ticks, 0.1 ms) keeps the current stream: push round trips
        /// wobble the estimate by microseconds, and rebuilding the stream allocates.</summary>
        private const double ClockHysteresisTicks = 1_000;

        private readonly int _capacity;
        private readonly Stack<BodyFrame> _spare = new Stack<BodyFrame>();
        private AlignedStream _stream;

        public SensorTimeline(int id, string name, JointSet jointSet, FrameRate rate, int capacity)
        {
            Id = id;
            Name = name;
            _capacity = Math.Max(2, capacity);
            Recording = new BodyRecording(jointSet, rate, name);
            _stream = new AlignedStream(Recording, ClockModel.Identity);
            Storage = new BodyFrame(jointSet);
        }

        public int Id { get; }

        public string Name { get; }

        /// <summary>The newest frames, oldest first, at most the capacity.</summary>
        public BodyRecording Recording { get; }

        /// <summary>Where this sensor's view of the instant being fused is sampled into.</summary>
        public BodyFrame Storage { get; }

        /// <summary>Hub clock - sensor clock at the last push (ClockOffsetEstimator), ticks.</summary>
        public long HubOffset { get; set; }

        /// <summary>Hub receive time of the newest frame.</summary>
        public long LastArrival { get; private set; }

        public ClockModel Clock => _stream.Clock;

        /// <summary>Reference time of the newest frame, ticks, rounded down; long.MinValue when empty. Rounded
        /// down, not to nearest: a frame a fraction of a tick before an instant does not bracket it, and
        /// counting it as covering would fuse that instant before the bracketing frame arrives.</summary>
        public long NewestReference => Recording.Frames.Count == 0
            ? long.MinValue
            : (long)Math.Floor(_stream.Clock.ToReference(Recording.Frames[Recording.Frames.Count - 1].Timestamp));

        public void Add(BodyFrame frame, long arrival)
        {
            var frames = Recording.Frames;
            BodyFrame kept;
            if (frames.Count >= _capacity)
            {
                kept = frames[0];
                frames.RemoveAt(0);
            }
            else
            {
                kept = _spare.Count > 0 ? _spare.Pop() : new BodyFrame(Recording.JointSet);
            }
            kept.CopyFrom(frame);
            frames.Add(kept);
            LastArrival = arrival;
        }

        /// <summary>Uses <paramref name="clock"/> from now on, unless it is within 0.1 ms of the current one.</summary>
        public void SetClock(ClockModel clock)
        {
            var current = _stream.Clock;
            double span = 60.0 * BodyFrame.TicksPerSecond;
            if (Math.Abs(clock.OffsetTicks - current.OffsetTicks) < ClockHysteresisTicks &&
                Math.Abs((clock.Rate - current.Rate) * span) < ClockHysteresisTicks)
                return;
            _stream = new AlignedStream(Recording, clock);
        }

        public bool TrySample(long referenceTicks) => _stream.TrySample(referenceTicks, Storage);

        /// <summary>The kept frame the last <see cref="TrySample"/> read or lies nearest (null when it returned false): the
        /// measured-noise weights measure on these, not on the blended sample. Valid until the next <see cref="Add"/>.</summary>
        public BodyFrame? Recorded => _stream.Recorded;

        /// <summary>The last sample's share of a recorded frame's noise variance (<see cref="AlignedStream.BlendVariance"/>).</summary>
        public float BlendVariance => _stream.BlendVariance;

        public void Clear()
        {
            foreach (var f in Recording.Frames)
                _spare.Push(f);
            Recording.Frames.Clear();
        }
    }
}
