// `kinectmocap bake`: a recording or take onto an avatar, written as BVH, glTF binary or curves CSV.
using System;
using System.CommandLine;
using System.Globalization;
using System.IO;
using Spectre.Console;

namespace KinectMocap.Cli
{
    internal static class BakeCommand
    {
        /// <summary>Bakes longer than this show a progress bar (on a terminal only).</summary>
        private const int ProgressFrom = 600;

        public static Command Create(CliContext context)
        {
            var input = new Argument<string>("INPUT")
            {
                Description = "The recording: a take (.kmtake), a KinectReader joints.csv (LabanotationSuite) or a kinectmocap CSV.",
            };
            var avatarOptions = AvatarOptions.Create();
            var avatar = avatarOptions.Avatar;
            var output = new Option<string>("--out", "-o")
            {
                Description = "The file to write: .bvh (metres, Y up, bones named after Unity's HumanBodyBones), .glb, " +
                              "or any name with --format curves.",
                Required = true,
                HelpName = "OUT",
            };
            var format = new Option<string?>("--format")
            {
                Description = "bvh: every solved frame, unreduced. glb: the reduced curves sampled at every frame, in a " +
                              "glTF binary with the skeleton and a stick figure. curves: the reduced curves as CSV, one row per " +
                              "key (bone, property, time, value, in tangent, out tangent). Default: from the --out extension " +
                              "(.bvh, .glb).",
                HelpName = "bvh|glb|curves",
            };
            format.AcceptOnlyFromAmong("bvh", "glb", "curves");
            var rotationError = new Option<float>("--rotation-error")
            {
                Description = "Keyframe reduction bound for bone rotations, degrees (glb and curves).",
                DefaultValueFactory = _ => 0.5f,
                HelpName = "DEG",
            };
            var positionError = new Option<float>("--position-error")
            {
                Description = "Keyframe reduction bound for the hips' position, millimetres (glb and curves).",
                DefaultValueFactory = _ => 0.5f,
                HelpName = "MM",
            };
            var noEdits = new Option<bool>("--no-edits") { Description = "Ignore the take's .edits file (trims and bone offsets) and bake every frame as recorded." };
            var filter = new Option<string>("--filter")
            {
                Description = "Smoothing preset. default, smooth and responsive run a zero-lag smoother over the whole take, " +
                              "forwards and backwards (a Kalman filter, then a Rauch-Tung-Striebel pass) that measures the take's " +
                              "noise, bridges brief glitches, holds bone lengths and keeps fast motion. kinect-sdk (the Kinect SDK " +
                              "sample's Holt filter) runs forwards only, as live tools do.",
                DefaultValueFactory = _ => "default",
            };
            filter.AcceptOnlyFromAmong("none", "default", "smooth", "responsive", "kinect-sdk");
            var mirror = new Option<bool>("--mirror") { Description = "Mirror the performer: the avatar raises its left hand when the person raises their right." };
            var lockInPlace = new Option<bool>("--lock-in-place") { Description = "Keep the hips over the avatar's rest spot horizontally (no travel)." };
            var noVertical = new Option<bool>("--no-vertical") { Description = "Ignore the performer's vertical motion (crouches, jumps): the hips keep their rest height." };
            var noGrounding = new Option<bool>("--no-grounding") { Description = "Do not place the lowest foot on the floor." };
            var footLock = new Option<bool>("--foot-lock")
            {
                Description = "Hold each planted foot still while it touches the floor: the body moves (and with both feet down " +
                              "the legs bend) to keep it on its spot, blending in and out; frames with no foot on the floor are not " +
                              "changed. Off by default (the body moves up to 15 cm from the performer's place, and legs lose a little accuracy).",
            };
            var noFootLock = new Option<bool>("--no-foot-lock") { Description = "Let planted feet follow the solved legs (the default; they may slide)." };
            var multiplier = new Option<float>("--movement-multiplier")
            {
                Description = "Scale of horizontal travel; 1 moves the avatar as far as the performer, scaled by leg length.",
                DefaultValueFactory = _ => 1f,
                HelpName = "X",
            };
            var body = new Option<string>("--body")
            {
                Description = "Which person drives the avatar: 'closest' to the sensor, the 'first' tracked, or a tracking id.",
                DefaultValueFactory = _ => "closest",
                HelpName = "closest|first|ID",
            };
            body.Validators.Add(r =>
            {
                var text = r.GetValueOrDefault<string>() ?? string.Empty;
                if (!OfflineBaker.TryParseBody(text, out _, out _))
                    r.AddError($"--body '{text}': use closest, first or a tracking id (a whole number)");
            });
            var height = new Option<float>("--height")
            {
                Description = "Height of the built-in mannequin in metres (0.5 to 3).",
                DefaultValueFactory = _ => 1.75f,
                HelpName = "M",
            };
            var unitScale = new Option<float?>("--unit-scale")
            {
                Description = "Metres per unit of a BVH avatar. Default: from the hips' rest height: under 5 units metres, " +
                              "5 to 30 CMU units (0.056444 m), above that centimetres.",
                HelpName = "M",
            };

            var command = new Command("bake",
                "Retargets a recording onto an avatar. A take's edits (TAKE.edits beside it, see 'kinectmocap trim') are " +
                "applied first: trimmed frames are dropped and bone offsets added to the solved poses.\n" +
                "Per frame: pick the body, undo the sensor's left/right swap when the person turns away, then solve each " +
                "bone's rotation from the tracked joints; the filter runs over the whole take first. A recording with " +
                "dropped frames (gaps over 1.5 frame intervals) is first resampled to its nominal rate by linear " +
                "interpolation. BVH gets one frame per resampled frame; glb and curves get keyframe-reduced curves, and " +
                "the bake report says how many keys were kept and the largest error they make. Units: metres, seconds.\n\n" +
                "Examples:\n  kinectmocap bake Ges01_wavehand.csv --avatar mannequin --filter smooth --out wave.bvh\n" +
                "  kinectmocap bake take.kmtake --out take.glb --rotation-error 1\n" +
                "  kinectmocap bake take.kmtake --format curves --out take-curves.csv")
            {
                input, avatar, output, format, filter, mirror, lockInPlace, noVertical, noGrounding, multiplier, body, height, unitScale,
                rotationError, positionError, noEdits, footLock, noFootLock,
            };
            command.Add(avatarOptions.Map);
            command.Add(avatarOptions.MapFile);
            command.SetAction(result =>
            {
                OfflineBaker.TryParseBody(result.GetValue(body)!, out var selection, out ulong id);
                var settings = new BakeSettings
                {
                    Selection = selection,
                    TrackingId = id,
                    Filter = OfflineBaker.ParseFilter(result.GetValue(filter)!),
                    RotationErrorDegrees = result.GetValue(rotationError),
                    PositionErrorMetres = result.GetValue(positionError) / 1000f,
                    Retarget = new RetargetOptions
                    {
                        Mirror = result.GetValue(mirror),
                        LockInPlace = result.GetValue(lockInPlace),
                        VerticalMovement = !result.GetValue(noVertical),
                        Grounding = !result.GetValue(noGrounding),
                        MovementMultiplier = result.GetValue(multiplier),
                    },
                };
                if (result.GetValue(footLock) && result.GetValue(noFootLock))
                    throw new CliException("--foot-lock and --no-foot-lock contradict each other; give one", CliException.BadUsage);
                if (result.GetValue(footLock) && result.GetValue(noGrounding))
                    throw new CliException("--foot-lock needs grounding; drop --no-grounding", CliException.BadUsage);
                settings.FootLock = result.GetValue(footLock);
                if (!float.IsFinite(settings.Retarget.MovementMultiplier))
                    throw new CliException("--movement-multiplier must be a finite number", CliException.BadUsage);
                if (!(settings.RotationErrorDegrees >= 0f && settings.RotationErrorDegrees <= 45f))
                    throw new CliException("--rotation-error is 0 to 45 degrees", CliException.BadUsage);
                if (!(settings.PositionErrorMetres >= 0f && settings.PositionErrorMetres <= 0.5f))
                    throw new CliException("--position-error is 0 to 500 mm", CliException.BadUsage);
                string outPath = result.GetValue(output)!;
                var chosen = ResolveFormat(result.GetValue(format), outPath);
                return Run(context, result.GetValue(input)!, result.GetValue(avatar)!, outPath, chosen, settings,
                    result.GetValue(height), result.GetValue(unitScale), !result.GetValue(noEdits), avatarOptions.ReadMap(result));
            });
            return command;
        }

        /// <summary>--format when given, otherwise the output's extension (.bvh, .glb).</summary>
        internal static BakeFormat ResolveFormat(string? format, string outputPath)
        {
            switch (format)
            {
                case "bvh": return BakeFormat.Bvh;
                case "glb": return BakeFormat.Glb;
                case "curves": return BakeFormat.Curves;
            }
            string ext = Path.GetExtension(outputPath).ToLowerInvariant();
            if (ext == ".bvh")
                return BakeFormat.Bvh;
            if (ext == ".glb")
                return BakeFormat.Glb;
            throw new CliException($"--out {outputPath}: cannot tell the format from '{ext}'; use .bvh or .glb, or pass --format bvh|glb|curves",
                CliException.BadUsage);
        }

        public static int Run(CliContext context, string inputPath, string avatarSpec, string outputPath, BakeFormat format,
            BakeSettings settings, float height, float? unitScale, bool useEdits, AvatarMap? map = null)
        {
            if (!File.Exists(inputPath))
                throw new CliException($"{inputPath}: no such file");
            var avatar = AvatarLoader.Load(avatarSpec, height, unitScale, out string avatarText, map ?? AvatarMap.None, context);
            // A take stays encoded (150 bytes a frame) and is decoded frame by frame into the pick; other
            // formats are read as frames, which the solve lets go once it has picked the bodies.
            var input = RecordingInput.Read(inputPath, packTake: true);
            input.WarnIfDamaged(context);
            // Weighted fusion has settled the left/right labels from every sensor's view (fusion.md): the single-sensor
            // turn-around correction, which assumes the person first faced the sensor, could only swap them back.
            var header = input.Take?.Header ?? input.Packed?.Header;
            if (header != null && header.Properties.TryGetValue("fusion.policy", out var fusion) && fusion == "weighted")
                settings.CorrectTurnAround = false;
            if (settings.Selection == BodySelection.TrackingId)
                OfflineBaker.RequireBody(input, settings.TrackingId, inputPath);
            var edits = useEdits ? LoadEdits(context, input) : null;

            var read = new ReadSummary(input);
            var (done, clip, bvh) = SolveForWriter(context, input, avatar, settings, edits, format);
            // The poses (about 1 KB a frame) are not needed by the writers: let them go before the glTF writer
            // builds its buffers.
            ReleaseGarbage();
            switch (format)
            {
                case BakeFormat.Bvh:
                    WriteBvh(bvh!, outputPath);
                    break;
                case BakeFormat.Glb:
                    TakeFiles.WriteWhole(outputPath, path => Gltf.GltfClipExporter.Export(clip!, path), false, out _);
                    break;
                default:
                    TakeFiles.WriteWhole(outputPath, path => CurvesCsv.Write(clip!, path), false, out _);
                    break;
            }
            Report(context, read, edits, done, avatarText, settings);
            if (clip != null)
                ReportClip(context, clip.Report, settings);
            string what = format switch
            {
                BakeFormat.Bvh => $"{done.FrameCount} BVH frames at {Fps(done.Rate)} fps",
                BakeFormat.Glb => $"a glTF binary ({done.FrameCount} frames at {Fps(done.Rate)} fps, one animation)",
                _ => $"{clip!.Report.Keys} keys on {clip.Report.Curves} curves as CSV",
            };
            context.WriteLine($"wrote {what} to {Path.GetFullPath(outputPath)}");
            return 0;
        }

        /// <summary>Solves and makes what the writer takes: the BVH document, or the reduced clip. The solved take
        /// is this method's alone, so it is garbage once it returns (in a Debug build too, which keeps a method's
        /// locals to its end).</summary>
        private static (SolveSummary Done, BakedClip? Clip, BvhDocument? Bvh) SolveForWriter(CliContext context, RecordingInput input,
            AvatarDefinition avatar, BakeSettings settings, EditList? edits, BakeFormat format)
        {
            var solved = Solve(context, input, avatar, settings, edits);
            var done = new SolveSummary(solved);
            ReleaseGarbage();
            if (format == BakeFormat.Bvh)
                return (done, null, OfflineBaker.ToBvh(solved));
            return (done, ClipBaker.ReduceConsuming(solved, settings), null);
        }

        /// <summary>A full compacting collection between the bake's stages, so the next stage reuses the
        /// memory the last one let go of (the take's frames, the reducer's scratch: hundreds of MB on a long
        /// take) instead of the process growing by it. Costs tens of milliseconds against seconds of work.</summary>
        private static void ReleaseGarbage()
        {
            // Aggressive also decommits what the collection freed (small-object memory is not reused for the
            // next stage's large arrays).
            GC.Collect(2, GCCollectionMode.Aggressive, blocking: true, compacting: true);
        }

        /// <summary>The .edits beside a take, or null (none, or not a take). Problems the list has against
        /// this take are warnings: the core applies each edit by its definition.</summary>
        internal static EditList? LoadEdits(CliContext context, RecordingInput input)
        {
            if (input.Format != RecordingFormat.Take)
                return null;
            string path = EditList.PathFor(input.Path);
            if (!File.Exists(path))
                return null;
            var edits = EditList.Load(path);
            foreach (var problem in edits.Validate(input.FrameCount))
                context.Error.WriteLine($"{KinectMocapCli.Name}: warning: {path}: {TrimCommand.Describe(edits, problem)}");
            return edits;
        }

        /// <summary>Solves for bake: the input's frames (its recording's list, or a packed take's bytes) are let
        /// go afterwards.</summary>
        internal static SolvedTake Solve(CliContext context, RecordingInput input, AvatarDefinition avatar, BakeSettings settings, EditList? edits)
        {
            SolvedTake SolveWith(Action<int, int>? progress) =>
                input.Packed != null
                    ? OfflineBaker.Solve(input.Packed, avatar, settings, edits, progress)
                    : OfflineBaker.Solve(input.Recording, avatar, settings, edits, progress, consume: true);
            if (!(context.IsTerminal && input.FrameCount >= ProgressFrom))
                return SolveWith(null);
            SolvedTake? done = null;
            context.Console.Progress().Start(ctx =>
            {
                var task = ctx.AddTask("baking", maxValue: input.FrameCount);
                done = SolveWith((i, n) =>
                {
                    task.MaxValue = n;
                    task.Value = i;
                });
            });
            return done!;
        }

        internal static void WriteBvh(BvhDocument document, string path) =>
            TakeFiles.WriteWhole(path, p => BvhWriter.Write(document, p), false, out _);

        internal static void Report(CliContext context, ReadSummary recording, EditList? edits, SolveSummary solved, string avatarText, BakeSettings settings)
        {
            var inv = CultureInfo.InvariantCulture;
            string fps = Fps(recording.NominalRate);
            context.WriteLine($"read {recording.Frames} frames ({recording.Duration.ToString("0.00", inv)} s) from {recording.SourceName}");
            int kept = recording.Frames;
            if (edits != null)
            {
                var frames = edits.KeptFrames(recording.Frames);
                kept = frames.Length;
                string range = kept > 0 ? $", source frames {frames[0]}..{frames[kept - 1]}" : string.Empty;
                context.WriteLine($"applied {edits.Cursor} edit{(edits.Cursor == 1 ? "" : "s")} from {EditList.PathFor(recording.SourceName)}: kept {kept} of {recording.Frames} frames{range}");
            }
            if (solved.DroppedFrames > 0 && settings.ResampleDroppedFrames)
                context.WriteLine($"resampled {kept} frames with {solved.DroppedFrames} dropped to {fps} fps ({solved.FrameCount} frames)");
            if (solved.FramesWithoutBody > 0)
                context.WriteLine($"{solved.FramesWithoutBody} frames had no tracked body (held, then eased to rest)");
            string filter = settings.Filter == BodyFilterPreset.None ? "no filter" : $"filter '{OfflineBaker.FilterNames[(int)settings.Filter]}' " +
                (settings.ZeroLag && OfflineSmootherSettings.FromPreset(settings.Filter) != null ? "over the whole take, forwards and backwards" : "forwards, as live");
            context.WriteLine($"retargeted onto {avatarText}, {filter}");
        }

        /// <summary>The bake report: how far keyframe reduction went and the largest error it makes,
        /// measured against the unreduced poses on every frame as a player evaluates the curves: each
        /// bone's world rotation (its parents' curves included), the hips' world position.</summary>
        internal static void ReportClip(CliContext context, BakeReport report, BakeSettings settings)
        {
            var inv = CultureInfo.InvariantCulture;
            context.WriteLine($"reduced to {report.Keys} keys on {report.Curves} curves from {report.UnreducedKeys} " +
                              $"(compression {report.CompressionRatio.ToString("0.0", inv)}x)");
            context.WriteLine($"max error {report.MaxRotationErrorDegrees.ToString("0.000", inv)}° world rotation " +
                              $"(bound {settings.RotationErrorDegrees.ToString("0.###", inv)}°), " +
                              $"{(report.MaxPositionErrorMetres * 1000).ToString("0.000", inv)} mm hips position " +
                              $"(bound {(settings.PositionErrorMetres * 1000).ToString("0.###", inv)} mm)");
        }

        /// <summary>What the bake report says about the recording as read, kept once its frames are released.</summary>
        internal readonly struct ReadSummary
        {
            public ReadSummary(RecordingInput input)
            {
                Frames = input.FrameCount;
                Duration = input.Duration;
                SourceName = input.Recording.SourceName;
                NominalRate = input.Recording.NominalRate;
            }

            public int Frames { get; }

            /// <summary>Seconds from the first frame to the last.</summary>
            public double Duration { get; }

            public string SourceName { get; }

            public FrameRate NominalRate { get; }
        }

        /// <summary>What the bake report says about the solve, kept once the poses are released.</summary>
        internal readonly struct SolveSummary
        {
            public SolveSummary(SolvedTake solved)
            {
                FrameCount = solved.FrameCount;
                Rate = solved.Rate;
                DroppedFrames = solved.DroppedFrames;
                FramesWithoutBody = solved.FramesWithoutBody;
            }

            public int FrameCount { get; }

            public FrameRate Rate { get; }

            public int DroppedFrames { get; }

            public int FramesWithoutBody { get; }
        }

        private static string Fps(FrameRate rate) => rate.FramesPerSecond.ToString("0.##", CultureInfo.InvariantCulture);
    }
}
