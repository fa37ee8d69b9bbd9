// Take + avatar + settings (+ edits) -> curves. Solving and reduction are separate steps so a
// caller can export the unreduced poses (BVH) or reduce the same solve with other tolerances.
using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Numerics;

namespace KinectMocap
{
    public static class ClipBaker
    {
        public static BakedClip Bake(BodyRecording take, AvatarDefinition avatar, BakeSettings settings, EditList? edits = null, IProgress<double>? progress = null)
        {
            var watch = Stopwatch.StartNew();
            var solved = Solve(take, avatar, settings, edits, progress);
            var clip = Reduce(solved, settings);
            clip.Report.SourceFrames = take.Frames.Count;
            clip.Report.Seconds = watch.Elapsed.TotalSeconds;
            return clip;
        }

        /// <summary>Solves every frame of the take onto the avatar, in the order offline work wants:
        /// Azure Kinect joints mapped to Kinect v2, dropped frames put back on the nominal grid, the
        /// body picked and its facing-away label swaps undone, then filtering (forwards and backwards
        /// over the whole take when <see cref="BakeSettings.ZeroLag"/>, so there is no lag) and the
        /// solver, frame by frame.</summary>
        /// <remarks>With <paramref name="edits"/>, trimmed frames are dropped first (a cut frame inside
        /// the take is then bridged like a dropped one), and each solved frame takes the bone offsets
        /// of the take frame nearest in time.</remarks>
        public static SolvedTake Solve(BodyRecording take, AvatarDefinition avatar, BakeSettings settings, EditList? edits = null, IProgress<double>? progress = null) =>
            SolveHeld(take, avatar, settings, edits, progress);

        /// <summary>As <see cref="Solve(BodyRecording, AvatarDefinition, BakeSettings, EditList?, IProgress{double}?)"/>,
        /// for a caller that read the take only to bake it (the CLI), in less memory: <paramref name="take"/>'s
        /// frame list is emptied as soon as its frames are picked, the picked bodies are kept in flat arrays
        /// (<see cref="PickedFrames"/>, about 360 bytes a frame against 1.3 KB as Body objects), smoothed and
        /// solved there (<see cref="CompactSolve"/>) and let go once solved (the result's
        /// <see cref="SolvedTake.SolvedInput"/> keeps its rate and name but no frames), and the garbage is
        /// collected between those stages rather than left for the generational GC, which otherwise keeps the
        /// dead take through the smoothing. The poses and times are the same as Solve's.</summary>
        public static SolvedTake SolveConsuming(BodyRecording take, AvatarDefinition avatar, BakeSettings settings, EditList? edits = null, IProgress<double>? progress = null) =>
            CompactSolve.Solve(new RecordingFrames(take), () =>
            {
                take.Frames.Clear();
                take.Frames.TrimExcess();
            }, avatar, settings, edits, progress);

        /// <summary>As <see cref="SolveConsuming(BodyRecording, AvatarDefinition, BakeSettings, EditList?, IProgress{double}?)"/>
        /// for a take kept as its file's bytes: each frame is decoded as the pick reaches it, so the take is never
        /// held as frame objects (1.4 KB a frame), and its bytes are released once its frames are picked. The poses
        /// and times are those of Solve on <see cref="TakeReader.ReadAll(string)"/>'s frames.</summary>
        public static SolvedTake SolveConsuming(PackedTake take, AvatarDefinition avatar, BakeSettings settings, EditList? edits = null, IProgress<double>? progress = null) =>
            CompactSolve.Solve(take ?? throw new ArgumentNullException(nameof(take)), take.Release, avatar, settings, edits, progress);

        private static SolvedTake SolveHeld(BodyRecording take, AvatarDefinition avatar, BakeSettings settings, EditList? edits, IProgress<double>? progress)
        {
            if (take.Frames.Count == 0)
                throw new MocapFormatException("the take holds no frames", take.SourceName);
            var selected = Select(take, settings, edits, out int dropped, out int withoutBody);
            // After the pick only the take's timestamps are read (edits are keyed by take frame).
            int takeFrames = take.Frames.Count;
            var takeTimes = edits != null ? Timestamps(take) : null;

            // The filters smooth Kinect v2's 25 joints; Azure's extras (slots 25..31) follow their anchors.
            var anchors = take.JointSet == JointSets.AzureKinect && settings.Filter != BodyFilterPreset.None
                ? new System.Numerics.Vector3[selected.Frames.Count * 2] : null;
            for (int i = 0; anchors != null && i < selected.Frames.Count; i++)
                if (selected.Frames[i].BodyCount > 0)
                {
                    anchors[2 * i] = selected.Frames[i].Bodies[0].Positions[(int)KinectV2Joint.SpineShoulder];
                    anchors[2 * i + 1] = selected.Frames[i].Bodies[0].Positions[(int)KinectV2Joint.Head];
                }
            if (settings.Filter != BodyFilterPreset.None)
            {
                // Offline presets get the whole-take smoother; any other (a live-only preset) or
                // ZeroLag off runs the live filter forwards, as the live path would.
                var offline = settings.ZeroLag ? OfflineSmootherSettings.FromPreset(settings.Filter) : null;
                if (offline != null)
                    OfflineSmoother.Apply(selected.Frames, offline);
                else
                {
                    var filter = new BodyFilter(JointSets.KinectV2, BodyFilterSettings.LivePreset(settings.Filter));
                    for (int i = 0; i < selected.Frames.Count; i++)
                        if (selected.Frames[i].BodyCount > 0)
                            filter.Step(selected.Frames[i].Bodies[0],
                                i == 0 ? 0f : (float)((selected.Frames[i].Timestamp - selected.Frames[i - 1].Timestamp) / (double)BodyFrame.TicksPerSecond));
                }
            }

            if (anchors != null)
                for (int i = 0; i < selected.Frames.Count; i++)
                    if (selected.Frames[i].BodyCount > 0)
                        AzureKinectExtras.FollowAnchors(selected.Frames[i].Bodies[0], anchors[2 * i], anchors[2 * i + 1]);

            var solver = new RetargetSolver(avatar, settings.Retarget);
            var offsets = edits != null ? new OffsetTracks(edits, solver.SolvedBones, selected.Frames.Count) : null;
            var none = new Body();
            int n = selected.Frames.Count;
            var poses = new PoseStore(solver.SolvedBones, n);
            var times = new float[n];
            long t0 = selected.Frames[0].Timestamp;
            for (int i = 0; i < n; i++)
            {
                var frame = selected.Frames[i];
                solver.FloorPlane = frame.FloorPlane;
                // A fresh pose each frame, as the solver has always been given; only its solved bones are kept.
                var pose = new HumanoidPose();
                solver.Solve(frame.BodyCount > 0 ? frame.Bodies[0] : none, frame.Timestamp, pose);
                if (offsets != null && offsets.Apply(i, NearestTakeFrame(takeTimes!, frame.Timestamp), pose, avatar))
                    solver.UpdateWorld(pose);
                poses.Set(i, pose);
                times[i] = (float)((frame.Timestamp - t0) / (double)BodyFrame.TicksPerSecond);
                if (progress != null && (i & 63) == 0)
                    progress.Report((double)i / n);
            }
            if (settings.SmoothRotations && settings.Filter != BodyFilterPreset.None)
                RotationSmoothing.Apply(poses, times, settings.Filter, solver);
            FootGrounding.Apply(poses, times, i => selected.Frames[i], solver, settings, takeTimes, edits);
            progress?.Report(1.0);
            return new SolvedTake(avatar, selected, times, poses, solver.SolvedBones, takeFrames, dropped, withoutBody, offsets);
        }

        internal static long[] Timestamps(BodyRecording take)
        {
            var times = new long[take.Frames.Count];
            for (int i = 0; i < times.Length; i++)
                times[i] = take.Frames[i].Timestamp;
            return times;
        }

        /// <summary>The take's frames, trimmed, mapped to Kinect v2 and resampled, reduced to one body
        /// per frame (the picked one, turn-corrected). Resampled frames are made one at a time and only
        /// the picked body kept, so no resampled copy of the whole take is held (it is as large as the take).</summary>
        private static BodyRecording Select(BodyRecording take, BakeSettings settings, EditList? edits, out int dropped, out int withoutBody)
        {
            var kept = Trim(take, edits);
            var input = ToKinectV2(kept);
            dropped = input.CountDroppedFrames();
            // The resampled frames come one at a time: only the picked body of each is kept.
            IEnumerable<BodyFrame> frames = dropped > 0 && settings.ResampleDroppedFrames ? RecordingResampler.Frames(input) : input.Frames;

            // One body per frame: the picked one, with its labels corrected.
            var selected = new BodyRecording(JointSets.KinectV2, input.NominalRate, input.SourceName);
            var selector = new BodySelector { Selection = settings.Selection, TrackingId = settings.TrackingId };
            var turn = new TurnAroundCorrector();
            withoutBody = 0;
            long previous = long.MinValue;
            int i = -1;
            foreach (var frame in frames)
            {
                i++;
                if (frame.Timestamp <= previous)
                    throw new MocapFormatException($"timestamp {frame.Timestamp} does not follow {previous}", take.SourceName, field: "timestamp", frame: i);
                previous = frame.Timestamp;
                var copy = selected.AddFrame(frame.Timestamp);
                copy.FloorPlane = frame.FloorPlane;
                copy.SensorId = frame.SensorId;
                var body = selector.Select(frame);
                if (body == null)
                {
                    withoutBody++;
                    continue;
                }
                var mine = copy.AddBody();
                mine.CopyFrom(body);
                if (settings.CorrectTurnAround)
                    turn.Correct(mine);
            }
            return selected;
        }

        internal static BodyRecording Trim(BodyRecording take, EditList? edits)
        {
            if (edits == null)
                return take;
            var keep = edits.KeptFrames(take.Frames.Count);
            if (keep.Length == take.Frames.Count)
                return take;
            if (keep.Length == 0)
                throw new MocapFormatException("the edits trim away every frame", take.SourceName);
            var trimmed = new BodyRecording(take.JointSet, take.NominalRate, take.SourceName);
            foreach (int i in keep)
                trimmed.Frames.Add(take.Frames[i]);
            return trimmed;
        }

        /// <summary>The take frame whose timestamp is nearest to <paramref name="timestamp"/> (edits are
        /// keyed by take frame, the solved frames may be resampled).</summary>
        internal static int NearestTakeFrame(long[] takeTimes, long timestamp)
        {
            var f = takeTimes;
            int lo = 0, hi = f.Length - 1;
            while (hi - lo > 1)
            {
                int mid = (lo + hi) >> 1;
                if (f[mid] <= timestamp)
                    lo = mid;
                else
                    hi = mid;
            }
            return timestamp - f[lo] <= f[hi] - timestamp ? lo : hi;
        }

        /// <summary>Reduces a solved take to curves within the settings' error bounds, where the player
        /// sees them: every bone's world rotation (its ancestors' curves included), its local rotation
        /// and the hips' world position stay within the bounds on every frame, and the report gives the
        /// largest errors measured there. A bound of 0 (or <see cref="BakeSettings.KeepEveryFrame"/>) keeps a key on
        /// every frame.</summary>
        public static BakedClip Reduce(SolvedTake solved, BakeSettings settings)
        {
            int n = solved.FrameCount;
            var avatar = solved.Avatar;
            var sk = avatar.Skeleton;
            float rotTol = settings.KeepEveryFrame ? 0f : Math.Max(0f, settings.RotationErrorDegrees) * MathF.PI / 180f;
            float posTol = settings.KeepEveryFrame ? 0f : Math.Max(0f, settings.PositionErrorMetres);
            bool everyRotation = !(rotTol > 0f), everyPosition = !(posTol > 0f);
            var curves = new List<BakedCurve>();
            var report = new BakeReport { Frames = n };
            double maxRot = WorldRotationReduction.Reduce(solved, rotTol, everyRotation, curves, out double maxLocal);

            // The hips' local position: the root motion, relative to the hips' transform parent at rest,
            // in that Transform's units (a parent scaled 100 takes centimetres-as-metres).
            var hipsParent = new RestParentFrame(sk, sk.GetParent(avatar.GetJoint(HumanBone.Hips)));
            var hipsTrack = new Vector3[n];
            for (int i = 0; i < n; i++)
                hipsTrack[i] = hipsParent.ToLocal(solved.HipsPosition(i));
            int hipsFirst = curves.Count;
            AddVector(curves, HumanBone.Hips, CurveProperty.PositionX, solved.Times, hipsTrack, everyPosition, posTol / hipsParent.LargestScale);

            if (solved.Offsets != null)
            {
                foreach (var (bone, positions, scales) in solved.Offsets.Tracks())
                {
                    // The bound is metres; the track is in the bone's parent's units.
                    if (positions != null && bone != HumanBone.Hips)
                        AddVector(curves, bone, CurveProperty.PositionX, solved.Times, positions, everyPosition,
                            posTol / new RestParentFrame(sk, sk.GetParent(avatar.GetJoint(bone))).LargestScale);
                    if (scales != null)
                        AddVector(curves, bone, CurveProperty.ScaleX, solved.Times, scales, settings.KeepEveryFrame, 1e-4f);
                }
            }

            // The hips' world position as played (the parent holds its rest pose) against the pose's.
            double maxPos = 0;
            for (int i = 0; i < n; i++)
            {
                float t = solved.Times[i];
                var local = new Vector3(curves[hipsFirst].Evaluate(t), curves[hipsFirst + 1].Evaluate(t), curves[hipsFirst + 2].Evaluate(t));
                maxPos = Math.Max(maxPos, hipsParent.MetresBetween(local, hipsTrack[i]));
            }

            int keyCount = 0;
            foreach (var c in curves)
                keyCount += c.Keys.Length;
            report.Curves = curves.Count;
            report.Keys = keyCount;
            report.UnreducedKeys = curves.Count * n;
            report.MaxRotationErrorDegrees = (float)(maxRot * 180.0 / Math.PI);
            report.MaxLocalRotationErrorDegrees = (float)(maxLocal * 180.0 / Math.PI);
            report.MaxPositionErrorMetres = (float)maxPos;
            return new BakedClip(avatar, solved.Rate, solved.Times, curves, report);
        }

        /// <summary>As <see cref="Reduce"/>, the same curves and report, for a caller that lets the solved take go
        /// afterwards (the CLI): first the poses' world rotations, positions and confidences, which the reducer
        /// does not read (about 700 bytes a frame of the mannequin's 1 KB), are let go and collected.
        /// <paramref name="solved"/>'s <see cref="SolvedTake.Poses"/> and <see cref="SolvedTake.GetPose"/>
        /// throw afterwards; its local rotations and hips positions remain.</summary>
        public static BakedClip ReduceConsuming(SolvedTake solved, BakeSettings settings)
        {
            solved.ReleaseAllButReduced();
            // Decommitted as well as freed, or the reducer's arrays come on top of them.
            CompactSolve.Collect();
            return Reduce(solved, settings);
        }

        private static void AddVector(List<BakedCurve> curves, HumanBone bone, CurveProperty first, float[] times, Vector3[] track, bool everyFrame, float tolerance)
        {
            var keys = everyFrame ? EveryFrame(times, track) : KeyframeReducer.ReduceVector(times, track, tolerance);
            for (int c = 0; c < 3; c++)
                curves.Add(new BakedCurve(bone, first + c, keys[c]));
        }

        /// <summary>A key on every frame, with linear tangents to the neighbours.</summary>
        internal static CurveKey[][] EveryFrame(float[] times, Quaternion[] track)
        {
            var v = new float[4][];
            for (int c = 0; c < 4; c++)
                v[c] = new float[track.Length];
            for (int i = 0; i < track.Length; i++)
            {
                v[0][i] = track[i].X;
                v[1][i] = track[i].Y;
                v[2][i] = track[i].Z;
                v[3][i] = track[i].W;
            }
            return Linear(times, v);
        }

        private static CurveKey[][] EveryFrame(float[] times, Vector3[] track)
        {
            var v = new float[3][];
            for (int c = 0; c < 3; c++)
                v[c] = new float[track.Length];
            for (int i = 0; i < track.Length; i++)
            {
                v[0][i] = track[i].X;
                v[1][i] = track[i].Y;
                v[2][i] = track[i].Z;
            }
            return Linear(times, v);
        }

        private static CurveKey[][] Linear(float[] t, float[][] v)
        {
            var keys = new CurveKey[v.Length][];
            int n = t.Length;
            for (int c = 0; c < v.Length; c++)
            {
                keys[c] = new CurveKey[n];
                for (int i = 0; i < n; i++)
                {
                    float inT = i > 0 ? (v[c][i] - v[c][i - 1]) / (t[i] - t[i - 1]) : 0f;
                    float outT = i < n - 1 ? (v[c][i + 1] - v[c][i]) / (t[i + 1] - t[i]) : 0f;
                    keys[c][i] = new CurveKey(t[i], v[c][i], i > 0 ? inT : outT, i < n - 1 ? outT : inT);
                }
            }
            return keys;
        }

        /// <summary>Azure Kinect takes are mapped to the Kinect v2 joints the solver reads.</summary>
        internal static BodyRecording ToKinectV2(BodyRecording take)
        {
            if (take.JointSet == JointSets.KinectV2)
                return take;
            if (take.JointSet != JointSets.AzureKinect)
                throw new MocapFormatException($"joint set {take.JointSet} cannot be baked (Kinect v2 or Azure Kinect)", take.SourceName);
            var converted = new BodyRecording(JointSets.KinectV2, take.NominalRate, take.SourceName);
            foreach (var frame in take.Frames)
                AzureKinectMapping.ToKinectV2(frame, converted.AddFrame(frame.Timestamp));
            return converted;
        }
    }
}
