// One sensor frame: up to six bodies with a timestamp from the sensor's clock and its floor plane.
using System;
using System.Numerics;

namespace KinectMocap
{
    public sealed class BodyFrame
    {
        /// <summary>Kinect v2 tracks up to six people.</summary>
        public const int MaxBodies = 6;

        /// <summary>Timestamps are 100-ns ticks (the unit of Kinect's RelativeTime and of TimeSpan).</summary>
        public const long TicksPerSecond = 10_000_000;

        private Body[] _bodies;

        public BodyFrame()
            : this(JointSets.KinectV2)
        {
        }

        /// <param name="bodyCapacity">Bodies to allocate storage for now (1..6). Live frames keep the
        /// default of six so they never allocate again; recordings hold thousands of frames, mostly
        /// with one body, and start with one (a body about 1.2 KB), growing on demand.</param>
        public BodyFrame(JointSet jointSet, int bodyCapacity = MaxBodies)
        {
            if (bodyCapacity < 1 || bodyCapacity > MaxBodies)
                throw new ArgumentOutOfRangeException(nameof(bodyCapacity), $"body capacity {bodyCapacity} is not in 1..{MaxBodies}");
            JointSet = jointSet;
            _bodies = new Body[bodyCapacity];
            for (int i = 0; i < bodyCapacity; i++)
                _bodies[i] = new Body();
        }

        public JointSet JointSet { get; set; }

        /// <summary>Which sensor produced the frame (0 for a single-sensor setup).</summary>
        public int SensorId { get; set; }

        /// <summary>Time of capture in 100-ns ticks of the sensor's clock; the origin is arbitrary and
        /// the interval is not constant (real recordings drop frames).</summary>
        public long Timestamp { get; set; }

        /// <summary>The floor in capture space as (normal, d) with normal·p + d = 0 on the floor;
        /// all zero when the sensor has not found it.</summary>
        public Vector4 FloorPlane { get; set; }

        public bool HasFloorPlane => FloorPlane != Vector4.Zero;

        /// <summary>How many of <see cref="Bodies"/> are in use, from index 0.</summary>
        public int BodyCount { get; private set; }

        /// <summary>Body storage (at least <see cref="BodyCount"/> long, at most <see cref="MaxBodies"/>);
        /// only the first <see cref="BodyCount"/> are valid.</summary>
        public Body[] Bodies => _bodies;

        public double TimeInSeconds => (double)Timestamp / TicksPerSecond;

        /// <summary>Takes the next body slot, cleared; throws when all six are in use.</summary>
        public Body AddBody()
        {
            if (BodyCount == MaxBodies)
                throw new InvalidOperationException($"a frame holds at most {MaxBodies} bodies");
            EnsureCapacity(BodyCount + 1);
            var body = _bodies[BodyCount++];
            body.Clear();
            return body;
        }

        /// <summary><see cref="AddBody"/> for a caller that writes the position, state and confidence of every joint
        /// below <paramref name="overwritten"/> before anyone reads them (fusion's output): those are not cleared
        /// first (<see cref="Body.ClearAllBut"/>).</summary>
        internal Body AddBody(int overwritten)
        {
            if (BodyCount == MaxBodies)
                throw new InvalidOperationException($"a frame holds at most {MaxBodies} bodies");
            EnsureCapacity(BodyCount + 1);
            var body = _bodies[BodyCount++];
            body.ClearAllBut(overwritten);
            return body;
        }

        /// <summary>The body with this tracking id, or null.</summary>
        public Body? FindBody(ulong trackingId)
        {
            for (int i = 0; i < BodyCount; i++)
                if (_bodies[i].TrackingId == trackingId)
                    return _bodies[i];
            return null;
        }

        private void EnsureCapacity(int bodies)
        {
            if (bodies <= _bodies.Length)
                return;
            int old = _bodies.Length;
            Array.Resize(ref _bodies, bodies);
            for (int i = old; i < bodies; i++)
                _bodies[i] = new Body();
        }

        public void Clear()
        {
            BodyCount = 0;
            Timestamp = 0;
            SensorId = 0;
            FloorPlane = Vector4.Zero;
        }

        public void CopyFrom(BodyFrame other)
        {
            JointSet = other.JointSet;
            SensorId = other.SensorId;
            Timestamp = other.Timestamp;
            FloorPlane = other.FloorPlane;
            EnsureCapacity(other.BodyCount);
            BodyCount = other.BodyCount;
            for (int i = 0; i < other.BodyCount; i++)
                _bodies[i].CopyFrom(other._bodies[i]);
        }

        public BodyFrame Clone()
        {
            var copy = new BodyFrame(JointSet, Math.Max(1, BodyCount));
            copy.CopyFrom(this);
            return copy;
        }
    }
}
