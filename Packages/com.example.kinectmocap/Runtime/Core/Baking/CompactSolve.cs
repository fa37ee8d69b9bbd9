// ClipBaker.SolveConsuming's path: the take picked into flat arrays (PickedFrames), smoothed there and
// solved frame by frame through one reused Body, so no Body object per frame is held past the pick.
using System;
using System.Collections.Generic;
using System.Numerics;

namespace KinectMocap
{
    /// <summary>The same steps, in the same order and with the same arithmetic, as ClipBaker's Solve (which
    /// stays the straightforward reference the tests compare against): pick, filter, extras, solve, rotation
    /// smoothing, grounding. Held per frame, stage by stage: the take as given (a PackedTake's bytes, about
    /// 150 bytes) and the picked frames (430 bytes for Kinect v2); the picked frames and the smoother's scratch
    /// (0.8 KB); the picked frames and the poses without world transforms (0.45 KB) where rotation smoothing
    /// recomputes them; then the grounding's 90 bytes and the whole pose store (1.07 KB).</summary>
    internal static class CompactSolve
    {
        /// <param name="release">Lets go of the take's frames once they are picked.</param>
        public static SolvedTake Solve(IFrameSequence take, Action release, AvatarDefinition avatar, BakeSettings settings, EditList? edits, IProgress<double>? progress)
        {
            if (take.Count == 0)
                throw new MocapFormatException("the take holds no frames", take.SourceName);
            var picked = Pick(take, settings, edits, out int dropped, out int withoutBody);
            int takeFrames = take.Count;
            var takeTimes = edits != null ? Timestamps(take) : null;
            var rate = take.NominalRate;
            string? name = take.SourceName;
            bool azure = take.JointSet == JointSets.AzureKinect;
            release();
            Collect();

            int n = picked.Count;
            var body = new Body();
            // The filters smooth Kinect v2's 25 joints; Azure's extras (slots 25..31) follow their anchors.
            var anchors = azure && settings.Filter != BodyFilterPreset.None ? new Vector3[n * 2] : null;
            for (int i = 0; anchors != null && i < n; i++)
                if (picked.HasBody(i))
                {
                    anchors[2 * i] = picked.Positions[i * picked.Stride + (int)KinectV2Joint.SpineShoulder];
                    anchors[2 * i + 1] = picked.Positions[i * picked.Stride + (int)KinectV2Joint.Head];
                }
            if (settings.Filter != BodyFilterPreset.None)
            {
                var offline = settings.ZeroLag ? OfflineSmootherSettings.FromPreset(settings.Filter) : null;
                if (offline != null)
                    OfflineSmoother.Apply(picked, offline);
                else
                {
                    var filter = new BodyFilter(JointSets.KinectV2, BodyFilterSettings.LivePreset(settings.Filter));
                    for (int i = 0; i < n; i++)
                        if (picked.Load(i, body))
                        {
                            filter.Step(body, i == 0 ? 0f : (float)((picked.Timestamp(i) - picked.Timestamp(i - 1)) / (double)BodyFrame.TicksPerSecond));
                            picked.Store(i, body);
                        }
                }
            }
            if (anchors != null)
                for (int i = 0; i < n; i++)
                    if (picked.Load(i, body))
                    {
                        AzureKinectExtras.FollowAnchors(body, anchors[2 * i], anchors[2 * i + 1]);
                        picked.Store(i, body);
                    }
            anchors = null;
            Collect();

            var solver = new RetargetSolver(avatar, settings.Retarget);
            var offsets = edits != null ? new OffsetTracks(edits, solver.SolvedBones, n) : null;
            var none = new Body();
            bool smoothRotations = settings.SmoothRotations && settings.Filter != BodyFilterPreset.None;
            // The rotation smoothing recomputes every world rotation and position: the solver's are not stored.
            var poses = new PoseStore(solver.SolvedBones, n, world: !(smoothRotations && RotationSmoothing.RecomputesWorld(n, settings.Filter)));
            var times = new float[n];
            long t0 = picked.Timestamp(0);
            var pose = new HumanoidPose();
            for (int i = 0; i < n; i++)
            {
                long ts = picked.Timestamp(i);
                solver.FloorPlane = picked.FloorPlane(i);
                // A fresh pose each frame, as Solve gives the solver; only its solved bones are kept.
                pose = new HumanoidPose();
                solver.Solve(picked.Load(i, body) ? body : none, ts, pose);
                if (offsets != null && offsets.Apply(i, ClipBaker.NearestTakeFrame(takeTimes!, ts), pose, avatar))
                    solver.UpdateWorld(pose);
                poses.Set(i, pose);
                times[i] = (float)((ts - t0) / (double)BodyFrame.TicksPerSecond);
                if (progress != null && (i & 63) == 0)
                    progress.Report((double)i / n);
            }
            // Only the grounding reads the picked frames from here on, and only their feet.
            var grounding = new GroundingFrames(picked);
            picked = null!;
            Collect();
            // The smoothing's scratch is collected before the world rotations and positions are stored.
            if (smoothRotations && RotationSmoothing.SmoothLocals(poses, times, settings.Filter))
            {
                Collect();
                RotationSmoothing.UpdateWorld(poses, solver);
            }
            FootGrounding.Apply(poses, times, grounding.Frame, solver, settings, takeTimes, edits);
            progress?.Report(1.0);
            // The solved input keeps the rate and name; its frames were never made.
            var input = new BodyRecording(JointSets.KinectV2, rate, name);
            return new SolvedTake(avatar, input, times, poses, solver.SolvedBones, takeFrames, dropped, withoutBody, offsets);
        }

        /// <summary>A full collection that also gives the freed memory back to the system where the runtime can
        /// (GCCollectionMode.Aggressive, value 3, .NET 7 on; a plain collection elsewhere). The take's frames are
        /// small objects and the stages' arrays large ones: memory freed by the one is not reused by the other,
        /// so without this the process keeps the take's share resident through smoothing and solving.</summary>
        internal static void Collect()
        {
            // Aggressive is 3 (Default 0, Forced 1, Optimized 2); netstandard2.1 does not name it.
            var aggressive = (GCCollectionMode)3;
            if (Enum.IsDefined(typeof(GCCollectionMode), aggressive))
                GC.Collect(2, aggressive, true, true);
            else
                GC.Collect();
        }

        /// <summary>ClipBaker's Select into flat arrays: trimmed, mapped to Kinect v2, resampled one frame at a
        /// time, the picked body turn-corrected.</summary>
        private static PickedFrames Pick(IFrameSequence take, BakeSettings settings, EditList? edits, out int dropped, out int withoutBody)
        {
            var input = PickInput.Of(take, edits);
            dropped = BodyRecording.CountDroppedFrames(input);
            bool resample = dropped > 0 && settings.ResampleDroppedFrames;
            IEnumerable<BodyFrame> frames = resample ? RecordingResampler.Frames(input) : InOrder(input);
            int count = resample ? RecordingResampler.ResampledFrameCount(input) : input.Count;

            var picked = new PickedFrames(count, take.JointSet == JointSets.AzureKinect ? Body.MaxJoints : JointSets.KinectV2.Count);
            var selector = new BodySelector { Selection = settings.Selection, TrackingId = settings.TrackingId };
            var turn = new TurnAroundCorrector();
            var mine = new Body();
            withoutBody = 0;
            long previous = long.MinValue;
            int i = -1;
            foreach (var frame in frames)
            {
                i++;
                if (frame.Timestamp <= previous)
                    throw new MocapFormatException($"timestamp {frame.Timestamp} does not follow {previous}", take.SourceName, field: "timestamp", frame: i);
                previous = frame.Timestamp;
                var body = selector.Select(frame);
                if (body == null)
                {
                    withoutBody++;
                    picked.Add(frame.Timestamp, frame.FloorPlane, null);
                    continue;
                }
                mine.CopyFrom(body);
                if (settings.CorrectTurnAround)
                    turn.Correct(mine);
                picked.Add(frame.Timestamp, frame.FloorPlane, mine);
            }
            return picked;
        }

        /// <summary>Every frame of <paramref name="frames"/>, one at a time.</summary>
        private static IEnumerable<BodyFrame> InOrder(IFrameSequence frames)
        {
            var scratch = new BodyFrame(frames.JointSet, 1);
            for (int i = 0; i < frames.Count; i++)
                yield return frames.Get(i, scratch);
        }

        private static long[] Timestamps(IFrameSequence take)
        {
            var times = new long[take.Count];
            for (int i = 0; i < times.Length; i++)
                times[i] = take.Timestamp(i);
            return times;
        }
    }
}
