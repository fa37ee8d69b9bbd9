// Records what the hub accepts as takes: one raw take per sensor session and one fused take, written
// on a thread of their own so disk stalls never delay a push. Frames are copied into a bounded queue;
// when the disk falls that far behind, further frames are counted as lost rather than blocking sensors.
using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Threading;
using System.Threading.Channels;

namespace KinectMocap.Hub
{
    internal sealed class HubRecorder : IDisposable
    {
        private const int QueueFrames = 8192;

        private readonly Channel<Entry> _queue = Channel.CreateBounded<Entry>(
            new BoundedChannelOptions(QueueFrames) { FullMode = BoundedChannelFullMode.DropWrite, SingleReader = true });
        private readonly ConcurrentBag<BodyFrame> _pool = new ConcurrentBag<BodyFrame>();
        private readonly Dictionary<string, TakeWriter> _writers = new Dictionary<string, TakeWriter>(StringComparer.Ordinal);
        private readonly Thread _thread;
        private readonly string _prefix;
        private readonly string? _fusionPolicy;
        private readonly string _fusedFile;
        private long _lost;

        /// <param name="fusionPolicy">"weighted" or "face-vote" when the fused stream is fused from a rig, written
        /// into the fused take's header as `fusion.policy` (as `kinectmocap fuse` does), so `bake` knows that
        /// weighted fusion has settled the left/right labels; null when the fused stream is one sensor's passed through.</param>
        public HubRecorder(string directory, string? fusionPolicy = null)
        {
            _fusionPolicy = fusionPolicy;
            Directory = Path.GetFullPath(directory);
            System.IO.Directory.CreateDirectory(Directory);
            _prefix = DateTime.UtcNow.ToString("yyyyMMdd-HHmmss", CultureInfo.InvariantCulture);
            _fusedFile = _prefix + "-fused.kmtake";
            _thread = new Thread(Write) { IsBackground = true, Name = "kinectmocap-hub recorder" };
            _thread.Start();
        }

        public string Directory { get; }

        /// <summary>Frames not recorded because the writer thread fell 8192 frames behind.</summary>
        public long Lost => Interlocked.Read(ref _lost);

        /// <summary>Frames waiting for the writer thread (lets a test driver stay below the 8192 that would drop).</summary>
        public int Queued => _queue.Reader.Count;

        /// <summary>The takes opened so far (their headers are on disk), by file name.</summary>
        public IReadOnlyCollection<string> Files
        {
            get
            {
                lock (_writers)
                    return new List<string>(_writers.Keys);
            }
        }

        public void Raw(HubSensor sensor, BodyFrame frame) =>
            Enqueue($"{_prefix}-raw-{sensor.Name}-{sensor.Hello.Session:x16}.kmtake", frame, sensor.Hello.NominalRate, sensor.Name);

        public void Fused(BodyFrame frame) =>
            Enqueue(_fusedFile, frame, null, "fused");


        private void Enqueue(string file, BodyFrame frame, Network.Protocol.FrameRateValue? rate, string source)
        {
            if (!_pool.TryTake(out var copy) || copy.JointSet != frame.JointSet)
                copy = new BodyFrame(frame.JointSet);
            copy.CopyFrom(frame);
            var nominal = rate != null && rate.Numerator > 0 && rate.Denominator > 0 ? new FrameRate(rate.Numerator, rate.Denominator) : FrameRate.Kinect30;
            if (!_queue.Writer.TryWrite(new Entry(file, copy, nominal, source)))
                Interlocked.Increment(ref _lost);
        }

        private void Write()
        {
            var reader = _queue.Reader;
            while (reader.WaitToReadAsync().AsTask().GetAwaiter().GetResult())
            {
                while (reader.TryRead(out var entry))
                {
                    try
                    {
                        WriterFor(entry).Append(entry.Frame);
                    }
                    catch (Exception e) when (e is IOException || e is UnauthorizedAccessException || e is ArgumentException)
                    {
                        Interlocked.Increment(ref _lost);
                    }
                    _pool.Add(entry.Frame);
                }
            }
            lock (_writers)
            {
                foreach (var writer in _writers.Values)
                    writer.Dispose();
            }
        }

        private TakeWriter WriterFor(Entry entry)
        {
            lock (_writers)
            {
                if (_writers.TryGetValue(entry.File, out var writer))
                    return writer;
                var header = new TakeHeader(entry.Frame.JointSet, entry.Rate);
                header.Sensors.Clear();
                header.Sensors.Add(new TakeSensor(entry.Frame.SensorId, System.Numerics.Vector3.Zero, System.Numerics.Quaternion.Identity));
                header.Properties["source"] = "kinectmocap-hub";
                header.Properties["sensor"] = entry.Source;
                if (entry.File == _fusedFile && _fusionPolicy != null)
                    header.Properties["fusion.policy"] = _fusionPolicy;
                writer = new TakeWriter(Path.Combine(Directory, entry.File), header);
                _writers.Add(entry.File, writer);
                return writer;
            }
        }

        /// <summary>Writes what is queued, closes every take (end records) and stops the thread.</summary>
        public void Dispose()
        {
            _queue.Writer.TryComplete();
            _thread.Join(TimeSpan.FromSeconds(10));
        }

        private readonly struct Entry
        {
            public Entry(string file, BodyFrame frame, FrameRate rate, string source)
            {
                File = file;
                Frame = frame;
                Rate = rate;
                Source = source;
            }

            public string File { get; }

            public BodyFrame Frame { get; }

            public FrameRate Rate { get; }

            public string Source { get; }
        }
    }
}
