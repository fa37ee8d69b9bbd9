// A recording file opened for a command: its frames, its format, and for a take the header and what the
// reader had to skip.
using System.IO;

namespace KinectMocap.Cli
{
    internal sealed class RecordingInput
    {
        private RecordingInput(string path, RecordingFormat format, BodyRecording recording, Take? take, PackedTake? packed = null)
        {
            Path = path;
            Format = format;
            Recording = recording;
            Take = take;
            Packed = packed;
        }

        public string Path { get; }

        public RecordingFormat Format { get; }

        /// <summary>The frames; for a take read packed, none (they are in <see cref="Packed"/>), only the joint
        /// set, rate and name.</summary>
        public BodyRecording Recording { get; }

        /// <summary>A take read with packTake: its frames kept as the file's bytes; null otherwise.</summary>
        public PackedTake? Packed { get; }

        /// <summary>The frames read, from whichever of <see cref="Recording"/> and <see cref="Packed"/> holds them.</summary>
        public int FrameCount => Packed?.FrameCount ?? Recording.Frames.Count;

        /// <summary>Seconds from the first frame to the last.</summary>
        public double Duration => Packed == null ? Recording.Duration
            : Packed.FrameCount < 2 ? 0 : (Packed.Timestamp(Packed.FrameCount - 1) - Packed.Timestamp(0)) / (double)BodyFrame.TicksPerSecond;

        /// <summary>The take as read (header and read report; its frames are in <see cref="Recording"/>,
        /// its own frame list is empty); null for CSV input.</summary>
        public Take? Take { get; }

        private TakeReadReport? Report => Take?.Report ?? Packed?.Report;

        public bool IsDamagedTake => Report != null && !Report.IsClean;

        public string FormatName => Describe(Format, Take?.Header ?? Packed?.Header);

        /// <summary>Reads any recording format; a damaged take is read up to what is intact (see
        /// <see cref="WarnIfDamaged"/>). Bad content throws MocapFormatException naming file and place.
        /// <paramref name="packTake"/>: a take's frames stay encoded in <see cref="Packed"/> (150 bytes a frame
        /// rather than 1.4 KB as frame objects), for bake.</summary>
        public static RecordingInput Read(string path, bool packTake = false)
        {
            if (Directory.Exists(path))
                throw new CliException($"{path}: is a directory, not a recording file");
            if (!File.Exists(path))
                throw new CliException($"{path}: no such file");
            var format = RecordingFile.Detect(path);
            if (format == RecordingFormat.Take && packTake)
            {
                var packed = PackedTake.Read(path);
                return new RecordingInput(path, format, new BodyRecording(packed.Header.JointSet, packed.Header.NominalRate, path), null, packed);
            }
            if (format == RecordingFormat.Take)
            {
                var take = TakeReader.ReadAll(path);
                // The frames move to the recording rather than being copied (Take.ToRecording): a
                // 60-minute take is about 150 MB of frame objects, and no command reads Take.Frames.
                var recording = new BodyRecording(take.Header.JointSet, take.Header.NominalRate, path);
                recording.Frames.AddRange(take.Frames);
                take.Frames.Clear();
                take.Frames.TrimExcess();
                return new RecordingInput(path, format, recording, take);
            }
            return new RecordingInput(path, format, RecordingFile.Read(path), null);
        }

        public static string Describe(RecordingFormat format, TakeHeader? header = null) =>
            format switch
            {
                RecordingFormat.KinectReaderCsv => "KinectReader CSV",
                RecordingFormat.MocapCsv => "kinectmocap CSV",
                RecordingFormat.Take => header != null ? $"kinectmocap take v1.{header.FormatMinorVersion}" : "kinectmocap take",
                _ => "unknown format",
            };

        /// <summary>One warning line on stderr for a take that was not read clean; the details are the
        /// read report (inspect prints it).</summary>
        public void WarnIfDamaged(CliContext context)
        {
            if (!IsDamagedTake)
                return;
            context.Error.WriteLine($"{KinectMocapCli.Name}: warning: {Path}: {Summary(Report!)}");
        }

        /// <summary>What is wrong with a take that is not clean, in one line.</summary>
        public static string Summary(TakeReadReport report)
        {
            var parts = new System.Collections.Generic.List<string>();
            if (report.FramesOutOfOrder > 0)
                parts.Add($"dropped {report.FramesOutOfOrder} frame{(report.FramesOutOfOrder == 1 ? "" : "s")} out of time order (repeated or appended out of order; the first after frame {report.FirstOutOfOrderAfter - 1})");
            if (report.IndexRejected)
                parts.Add("the seek index does not match the frame records (ignored; frames found by a full scan)");
            if (report.Skips.Count > 0)
                parts.Add($"damaged, skipped {report.BytesSkipped} bytes in {report.Skips.Count} run{(report.Skips.Count == 1 ? "" : "s")}");
            if (!report.HasEndRecord)
                parts.Add("not closed (no end record: the writer stopped before finishing)");
            else if (report.FramesWritten != report.FramesRead)
                parts.Add($"the end record says {report.FramesWritten} frames were written, {report.FramesRead} were read");
            return string.Join("; ", parts) + $"; using the {report.FramesRead} intact frames";
        }
    }
}
