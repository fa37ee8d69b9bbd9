// The offline post-pass over a solved take that puts the feet on the floor after every filter has
// run: the hips are moved up or down so the lowest foot is where the performer's is, no foot ends
// below the floor, and (optionally) planted feet are held still by ContactLock.
using System;
using System.Numerics;

namespace KinectMocap
{
    internal static class FootGrounding
    {
        /// <summary>Grounds <paramref name="poses"/> (one per frame of <paramref name="input"/>, the
        /// frames the solver saw, by index (the frame returned may be reused from call to call), in the output's space: floor at y = 0) in place.</summary>
        /// <remarks>A rotation filter that ran after the solver changed the legs, so the solver's own
        /// per-frame grounding no longer holds; it is redone here the same way (the performer's lowest
        /// ankle or foot joint above where it stands, scaled by leg length) with the bake's final leg
        /// scale. A hips translation from <paramref name="edits"/> stays on top of it. Frames without a
        /// tracked performer (held poses) are only kept off the floor.</remarks>
        /// <remarks><paramref name="takeTimes"/>: the take's timestamps, for the edits (null without edits).
        /// Foot lock works on a pose object per frame, made for it and stored back (2.8 KB a frame while it runs).</remarks>
        public static void Apply(PoseStore poses, float[] times, Func<int, BodyFrame> input, RetargetSolver solver, BakeSettings settings,
            long[]? takeTimes, EditList? edits)
        {
            if (!settings.Retarget.Grounding || poses.Count == 0)
                return;
            Reground(poses, input, solver, takeTimes, edits, settings.Filter != BodyFilterPreset.None);
            if (settings.FootLock)
            {
                var each = poses.ToPoses();
                var contacts = new FootContacts(settings.FootContactHeightMetres, settings.FootContactSpeed);
                var planted = new[]
                {
                    contacts.Detect(each, times, solver, 0, settings.FootLockBlendFrames),
                    contacts.Detect(each, times, solver, 1, settings.FootLockBlendFrames),
                };
                ContactLock.Apply(each, planted, solver, settings.FootLockBlendFrames, settings.FootLockSlackMetres);
                for (int i = 0; i < each.Length; i++)
                    poses.Set(i, each[i]);
            }
        }

        /// <summary>The lowest foot's height above the floor (metres): each Foot and Toes bone against its
        /// own rest height (<see cref="RetargetSolver.RestHeightAboveFloor"/>), the least of them; of one
        /// side (0 left, 1 right) or both (-1). float.MaxValue where no foot bone is solved.</summary>
        public static float FootHeight(HumanoidPose pose, RetargetSolver solver, int side = -1)
        {
            float lowest = float.MaxValue;
            for (int i = 0; i < 4; i++)
            {
                var bone = RetargetSolver.FootBones[i];
                if ((side < 0 || (i & 1) == side) && solver.Solves(bone))
                    lowest = MathF.Min(lowest, pose.WorldPositions[(int)bone].Y - solver.RestHeightAboveFloor(bone));
            }
            return lowest;
        }

        private static void Reground(PoseStore poses, Func<int, BodyFrame> input, RetargetSolver solver, long[]? takeTimes, EditList? edits, bool smooth)
        {
            var standLowest = new[] { float.MaxValue, float.MaxValue, float.MaxValue, float.MaxValue };
            float scale = solver.LegScale;
            var sk = solver.Avatar.Skeleton;
            int hipsParent = sk.GetParent(solver.Avatar.GetJoint(HumanBone.Hips));
            var hipsParentRest = hipsParent >= 0 ? sk.RestWorldRotation(hipsParent) : Quaternion.Identity;
            var mirrored = new Body();
            var pose = new HumanoidPose();
            // First, per frame, how far the grounded hips are from where the pelvis alone would put them (NaN
            // where no tracked performer says), smoothed over time: per frame the grounding follows the lowest
            // ankle or foot joint, whose leftover noise would otherwise move the whole body. 24 bytes a frame
            // while it runs. An unfiltered bake is left exactly as measured, and so is
            // one whose hips do not follow the pelvis up and down (then the grounding is all the vertical motion).
            smooth = smooth && solver.Options.VerticalMovement;
            int n = poses.Count;
            var offset = new float[n];
            var pelvis = new float[n];
            var footBelowHips = new float[n];
            var seconds = new double[n];
            for (int i = 0; i < n; i++)
            {
                offset[i] = float.NaN;
                pelvis[i] = float.NaN;
                poses.Get(i, pose);
                var frame = input(i);
                seconds[i] = (double)frame.Timestamp / BodyFrame.TicksPerSecond;
                float lowest = FootHeight(pose, solver);
                if (lowest == float.MaxValue || !pose.IsValid || frame.BodyCount == 0)
                    continue;
                var body = frame.Bodies[0];
                if (solver.Options.Mirror)
                {
                    // The solver measured the mirrored body: the same heights, the sides swapped.
                    mirrored.CopyFrom(body);
                    KinectV2Sides.Mirror(mirrored);
                    body = mirrored;
                }
                uint has = RetargetSolver.PresentJoints(body);
                float perf = RetargetSolver.HeightAboveStanding(body.Positions, has, frame.FloorPlane, standLowest);
                if (perf == float.MaxValue)
                    continue;
                float shift = perf * scale - lowest;
                if (!smooth)
                {
                    offset[i] = shift;
                    continue;
                }
                // The pelvis height as the solver's root takes it (RootPosition; any constant is fine, only the
                // offset's change over time is smoothed). A frame without the pelvis keeps its own shift (in
                // pelvis[], its offset NaN) and breaks the run.
                if ((has & (1u << (int)KinectV2Joint.SpineBase)) == 0)
                {
                    pelvis[i] = shift;
                    continue;
                }
                var sb = body.Positions[(int)KinectV2Joint.SpineBase];
                var plane = frame.FloorPlane;
                pelvis[i] = (plane != Vector4.Zero ? plane.X * sb.X + plane.Y * sb.Y + plane.Z * sb.Z + plane.W : sb.Y) * scale;
                offset[i] = pose.HipsPosition.Y + shift - pelvis[i];
                footBelowHips[i] = lowest - pose.HipsPosition.Y;
            }
            if (smooth)
            {
                // On the frame grid, as the smoothers before it (see FrameGrid).
                var grid = new double[n];
                if (FrameGrid.TrySnap(seconds, n, grid, new long[n]))
                    seconds = grid;
                GroundingHeightSmoother.Smooth(offset, seconds);
                // Where the smoothed height puts a foot under the floor, lift by a smooth envelope of how far:
                // lifting just those frames would step the whole body there and back.
                var lift = footBelowHips;
                for (int i = 0; i < n; i++)
                    lift[i] = float.IsNaN(offset[i]) ? 0f : MathF.Max(0f, -(footBelowHips[i] + pelvis[i] + offset[i]));
                GroundingHeightSmoother.Envelope(lift, seconds);
                for (int i = 0; i < n; i++)
                    offset[i] += lift[i];
            }
            for (int i = 0; i < n; i++)
            {
                poses.Get(i, pose);
                float lowest = FootHeight(pose, solver);
                if (lowest == float.MaxValue)
                    continue;
                float shift;
                if (!float.IsNaN(offset[i]))
                    shift = (smooth ? pelvis[i] + offset[i] - pose.HipsPosition.Y : offset[i])
                            + EditedHipsHeight(takeTimes, edits, input(i).Timestamp, hipsParentRest);
                else if (!float.IsNaN(pelvis[i]))
                    shift = pelvis[i] + EditedHipsHeight(takeTimes, edits, input(i).Timestamp, hipsParentRest); // no pelvis: its own shift
                else
                    shift = MathF.Max(0f, -lowest);
                // Nothing below the floor, whatever a hips edit or the smoothing asked for.
                shift = MathF.Max(shift, -lowest);
                if (shift != 0f)
                {
                    Shift(pose, solver, shift);
                    poses.Set(i, pose);
                }
            }
        }

        /// <summary>The vertical part of the edits' hips translation at the take frame nearest in time
        /// (as the bake applied it), metres; 0 without edits.</summary>
        private static float EditedHipsHeight(long[]? takeTimes, EditList? edits, long timestamp, Quaternion hipsParentRest)
        {
            if (edits == null || takeTimes == null)
                return 0f;
            edits.GetBoneOffset(ClipBaker.NearestTakeFrame(takeTimes, timestamp), HumanBone.Hips, out var t, out _, out _);
            return Vector3.Transform(t, hipsParentRest).Y;
        }

        /// <summary>Moves the whole pose up by <paramref name="dy"/> metres.</summary>
        private static void Shift(HumanoidPose pose, RetargetSolver solver, float dy)
        {
            var hips = pose.HipsPosition;
            hips.Y += dy;
            pose.HipsPosition = hips;
            foreach (var bone in solver.SolvedBones)
                pose.WorldPositions[(int)bone].Y += dy;
        }
    }
}
