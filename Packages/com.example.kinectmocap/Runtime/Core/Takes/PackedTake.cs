// A take read whole but kept as its file's bytes (about 150 bytes a frame, against 1.4 KB a frame as
// BodyFrame objects): the intact frames ReadAll would give, each decoded when it is asked for.
using System;
using System.Collections.Generic;
using System.IO;

namespace KinectMocap
{
    /// <summary>The frames of <see cref="TakeReader.ReadAll(string)"/> (the same intact, in-order frames and the
    /// same <see cref="Report"/>), for a caller that reads each frame a few times in order rather than holding
    /// them all: a long bake (<see cref="ClipBaker.SolveConsuming(PackedTake, AvatarDefinition, BakeSettings, EditList?, IProgress{double}?)"/>).</summary>
    public sealed class PackedTake : IFrameSequence
    {
        private readonly TakeFrameCodec _codec;
        private readonly long[] _timestamps;
        // Where each kept frame's payload starts in _data, and its length.
        private readonly int[] _payloadAt;
        private readonly ushort[] _payloadLength;
        private byte[]? _data;

        private PackedTake(TakeHeader header, TakeReadReport report, byte[] data, List<long> timestamps, List<int> payloadAt, List<ushort> payloadLength)
        {
            Header = header;
            Report = report;
            _data = data;
            _codec = new TakeFrameCodec(header.JointSet);
            _timestamps = timestamps.ToArray();
            _payloadAt = payloadAt.ToArray();
            _payloadLength = payloadLength.ToArray();
        }

        /// <summary>Reads a take file, recovering what is intact, as <see cref="TakeReader.ReadAll(string)"/> does.</summary>
        /// <exception cref="MocapFormatException">The header is unusable.</exception>
        public static PackedTake Read(string path) => Read(File.ReadAllBytes(path), path);

        /// <summary>A take from its bytes (kept, not copied).</summary>
        /// <exception cref="MocapFormatException">The header is unusable.</exception>
        public static PackedTake Read(byte[] data, string sourceName)
        {
            var header = TakeHeaderCodec.Decode(data, sourceName, out int headerLength);
            var report = new TakeReadReport(sourceName);
            var collector = new Collector(header.JointSet);
            TakeRecordScanner.Scan(data, headerLength, report, collector);
            return new PackedTake(header, report, data, collector.Timestamps, collector.PayloadAt, collector.PayloadLength);
        }

        public TakeHeader Header { get; }

        /// <summary>What reading found, as ReadAll's <see cref="Take.Report"/>.</summary>
        public TakeReadReport Report { get; }

        public string SourceName => Report.SourceName;

        public int FrameCount => _timestamps.Length;

        /// <summary>Frame <paramref name="index"/>'s timestamp (100-ns ticks); available after <see cref="Release"/> too.</summary>
        public long Timestamp(int index) => _timestamps[index];

        /// <summary>Decodes frame <paramref name="index"/> (0-based, the intact frames in file order) into
        /// <paramref name="into"/>, as ReadAll decoded it.</summary>
        /// <exception cref="InvalidOperationException">The bytes were released.</exception>
        public void ReadFrame(int index, BodyFrame into)
        {
            if (into == null)
                throw new ArgumentNullException(nameof(into));
            var data = _data ?? throw new InvalidOperationException("the take's bytes were released after the bake read its frames");
            // Decoded once already, when the take was read: it decodes again.
            if (!_codec.TryDecode(data.AsSpan(_payloadAt[index], _payloadLength[index]), into))
                throw new InvalidOperationException($"frame {index} no longer decodes");
        }

        /// <summary>Lets go of the file's bytes (frames can no longer be read; timestamps can).</summary>
        internal void Release() => _data = null;

        JointSet IFrameSequence.JointSet => Header.JointSet;

        FrameRate IFrameSequence.NominalRate => Header.NominalRate;

        int IFrameSequence.Count => FrameCount;

        BodyFrame IFrameSequence.Get(int index, BodyFrame scratch)
        {
            ReadFrame(index, scratch);
            return scratch;
        }

        /// <summary>ReadAll's FrameCollector, keeping where each frame is instead of the frame.</summary>
        private sealed class Collector : ITakeRecordSink
        {
            private readonly TakeFrameCodec _codec;
            private readonly BodyFrame _scratch;
            private readonly TakeFrameOrder _order = new TakeFrameOrder();

            public Collector(JointSet jointSet)
            {
                _codec = new TakeFrameCodec(jointSet);
                _scratch = new BodyFrame(jointSet, 1);
            }

            public List<long> Timestamps { get; } = new List<long>();

            public List<int> PayloadAt { get; } = new List<int>();

            public List<ushort> PayloadLength { get; } = new List<ushort>();

            public TakeSkipReason? OnFrame(ReadOnlySpan<byte> payload, long offset)
            {
                if (!_codec.TryDecode(payload, _scratch))
                    return TakeSkipReason.MalformedRecord;
                if (!_order.Follows(_scratch.SensorId, _scratch.Timestamp))
                    return TakeSkipReason.FrameOutOfOrder;
                Timestamps.Add(_scratch.Timestamp);
                PayloadAt.Add(checked((int)offset + TakeFormat.RecordHeaderLength));
                PayloadLength.Add(checked((ushort)payload.Length));
                return null;
            }
        }
    }
}
