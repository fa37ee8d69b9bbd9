// Bakes a whole recording onto an avatar for the CLI: the core solves it (ClipBaker.Solve), this
// class turns the poses into BVH frames, reports progress and parses the bake options.
using System;
using System.Collections.Generic;

namespace KinectMocap.Cli
{
    internal static class OfflineBaker
    {
        /// <summary>Solves the whole recording (the core's order of work, ClipBaker.Solve), with the edits'
        /// trims and bone offsets when given. <paramref name="progress"/> gets (frames done, frames in all).
        /// <paramref name="consume"/>: empty the recording's frame list once its frames are picked (ClipBaker.SolveConsuming),
        /// for a bake that reads the recording only to solve it.</summary>
        public static SolvedTake Solve(BodyRecording recording, AvatarDefinition avatar, BakeSettings settings,
            EditList? edits = null, Action<int, int>? progress = null, bool consume = false)
        {
            var report = progress == null ? null : new FrameProgress(progress, recording.Frames.Count);
            return consume
                ? ClipBaker.SolveConsuming(recording, avatar, settings, edits, report)
                : ClipBaker.Solve(recording, avatar, settings, edits, report);
        }

        /// <summary>As <see cref="Solve(BodyRecording, AvatarDefinition, BakeSettings, EditList?, Action{int, int}?, bool)"/>
        /// with consume, for a take read packed: its frames decoded one at a time into the pick
        /// (ClipBaker.SolveConsuming), its bytes released afterwards.</summary>
        public static SolvedTake Solve(PackedTake take, AvatarDefinition avatar, BakeSettings settings,
            EditList? edits = null, Action<int, int>? progress = null)
        {
            var report = progress == null ? null : new FrameProgress(progress, take.FrameCount);
            return ClipBaker.SolveConsuming(take, avatar, settings, edits, report);
        }

        /// <summary>One BVH frame per solved frame, at the solved rate (the nominal grid when resampled).</summary>
        public static BvhDocument ToBvh(SolvedTake solved)
        {
            var export = new HumanoidBvhExport(solved.Avatar, solved.FrameCount, solved.Rate);
            // One pose object, filled from the solve's compact storage frame by frame.
            var pose = new HumanoidPose();
            for (int i = 0; i < solved.FrameCount; i++)
            {
                solved.GetPose(i, pose);
                export.SetFrame(i, pose);
            }
            return export.Document;
        }

        private sealed class FrameProgress : IProgress<double>
        {
            private readonly Action<int, int> _report;
            private readonly int _frames;

            public FrameProgress(Action<int, int> report, int frames)
            {
                _report = report;
                _frames = frames;
            }

            public void Report(double value) => _report((int)Math.Round(value * _frames), _frames);
        }

        /// <summary>BodySelection from the --body argument: closest, first, or a tracking id.</summary>
        public static bool TryParseBody(string text, out BodySelection selection, out ulong trackingId)
        {
            trackingId = 0;
            selection = BodySelection.Closest;
            if (string.Equals(text, "closest", StringComparison.OrdinalIgnoreCase))
                return true;
            if (string.Equals(text, "first", StringComparison.OrdinalIgnoreCase))
            {
                selection = BodySelection.FirstTracked;
                return true;
            }
            selection = BodySelection.TrackingId;
            return ulong.TryParse(text, System.Globalization.NumberStyles.None, System.Globalization.CultureInfo.InvariantCulture, out trackingId);
        }

        /// <summary>For --body ID: a CliException (exit 1) listing the ids present when no frame holds a
        /// body with that tracking id, rather than a bake of the rest pose.</summary>
        public static void RequireBody(RecordingInput input, ulong trackingId, string path)
        {
            var ids = new List<ulong>();
            foreach (var frame in Frames(input))
                for (int b = 0; b < frame.BodyCount; b++)
                {
                    ulong id = frame.Bodies[b].TrackingId;
                    if (id == trackingId)
                        return;
                    if (!ids.Contains(id))
                        ids.Add(id);
                }
            string present = ids.Count == 0 ? "it holds no bodies" : "ids present: " + string.Join(", ", ids);
            throw new CliException($"{path}: --body {trackingId}: no body with that tracking id; {present} (see 'kinectmocap inspect {path}')");
        }

        /// <summary>The input's frames in order (a packed take's decoded one at a time into one frame).</summary>
        private static IEnumerable<BodyFrame> Frames(RecordingInput input)
        {
            if (input.Packed == null)
            {
                foreach (var frame in input.Recording.Frames)
                    yield return frame;
                yield break;
            }
            var scratch = new BodyFrame(input.Packed.Header.JointSet, 1);
            for (int i = 0; i < input.Packed.FrameCount; i++)
            {
                input.Packed.ReadFrame(i, scratch);
                yield return scratch;
            }
        }

        /// <summary>The CLI names of the presets, indexed by BodyFilterPreset value.</summary>
        public static readonly IReadOnlyList<string> FilterNames = new[] { "none", "default", "smooth", "responsive", "kinect-sdk" };

        public static BodyFilterPreset ParseFilter(string name) =>
            name.ToLowerInvariant() switch
            {
                "none" => BodyFilterPreset.None,
                "smooth" => BodyFilterPreset.Smooth,
                "responsive" => BodyFilterPreset.Responsive,
                "kinect-sdk" => BodyFilterPreset.KinectSdk,
                _ => BodyFilterPreset.Default,
            };
    }
}
