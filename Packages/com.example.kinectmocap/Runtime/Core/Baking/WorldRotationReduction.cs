// Keyframe reduction of a solved take's bone rotations with the bound on each bone's world
// rotation, as the player composes it, and on its local rotation. Bones are fitted parent first;
// each curve is held within the bound of two targets on every frame: the local rotation that puts
// the bone at its unreduced world rotation under its parent's curves as played (so errors do not
// add up down a limb: a bone takes up its ancestors' error instead of adding its own) and its
// unreduced local rotation.
using System;
using System.Collections.Generic;
using System.Numerics;

namespace KinectMocap
{
    internal static class WorldRotationReduction
    {
        /// <summary>Adds the four rotation curves of every solved bone to <paramref name="curves"/>, with
        /// every bone's world and local rotation within <paramref name="toleranceRadians"/> of the
        /// unreduced pose's on every frame (every frame a key when <paramref name="everyFrame"/>).
        /// Returns the largest world rotation error on any frame and bone, radians, measured as the
        /// player evaluates the curves: Hermite on the four components, normalised, times the parent's
        /// world rotation; joints without curves keep their rest local rotation. <paramref name="maxLocal"/>
        /// is the largest local rotation error, radians.</summary>
        public static double Reduce(SolvedTake solved, float toleranceRadians, bool everyFrame, List<BakedCurve> curves, out double maxLocal)
        {
            var avatar = solved.Avatar;
            var sk = avatar.Skeleton;
            int n = solved.FrameCount;
            int joints = sk.Count;
            var boneAt = new int[joints];
            for (int j = 0; j < joints; j++)
                boneAt[j] = -1;
            foreach (var bone in solved.Bones)
                boneAt[avatar.GetJoint(bone)] = (int)bone;
            // Only joints on the way to an animated bone need world rotations (parents precede children).
            var needed = new bool[joints];
            for (int j = joints - 1; j >= 0; j--)
            {
                needed[j] |= boneAt[j] >= 0;
                if (needed[j] && sk.GetParent(j) >= 0)
                    needed[sk.GetParent(j)] = true;
            }

            // A joint's world rotations (exact and as played) are read only by its children: each pair is let go
            // after its last needed child, so only the open branches' tracks are held (32 bytes a frame each;
            // all of them at once were 0.8 KB a frame for the mannequin, the peak of a long glb bake).
            var lastChild = new int[joints];
            for (int j = 0; j < joints; j++)
            {
                lastChild[j] = -1;
                int parent = sk.GetParent(j);
                if (needed[j] && parent >= 0)
                    lastChild[parent] = j;
            }
            var truth = new Quaternion[joints][];
            var played = new Quaternion[joints][];
            var target = new Quaternion[n];
            var locals = new Quaternion[n];
            double worst = 0;
            maxLocal = 0;
            for (int j = 0; j < joints; j++)
            {
                if (!needed[j])
                    continue;
                int p = sk.GetParent(j);
                var exact = truth[j] = new Quaternion[n];
                var seen = played[j] = new Quaternion[n];
                int b = boneAt[j];
                if (b < 0)
                {
                    var rest = sk[j].LocalRotation;
                    for (int i = 0; i < n; i++)
                    {
                        exact[i] = p < 0 ? rest : truth[p][i] * rest;
                        seen[i] = p < 0 ? rest : played[p][i] * rest;
                    }
                    Release(j, p);
                    continue;
                }

                for (int i = 0; i < n; i++)
                {
                    var local = locals[i] = solved.LocalRotation(i, (HumanBone)b);
                    exact[i] = p < 0 ? local : truth[p][i] * local;
                    // The local rotation that, under the parent as played, lands on the exact world rotation:
                    // the angle between world rotations is the angle between these locals.
                    target[i] = p < 0 || everyFrame ? local : Quaternion.Normalize(Quaternion.Conjugate(played[p][i]) * exact[i]);
                }
                Rotations.MakeContinuous(target);
                var keys = everyFrame ? ClipBaker.EveryFrame(solved.Times, target) : KeyframeReducer.ReduceRotation(solved.Times, Halfway(target, locals), target, locals, toleranceRadians);
                var four = new BakedCurve[4];
                for (int c = 0; c < 4; c++)
                    curves.Add(four[c] = new BakedCurve((HumanBone)b, CurveProperty.RotationX + c, keys[c]));

                for (int i = 0; i < n; i++)
                {
                    var q = BakedClip.Normalised(four[0], four[1], four[2], four[3], solved.Times[i]);
                    seen[i] = p < 0 ? q : played[p][i] * q;
                    worst = Math.Max(worst, Rotations.Angle(seen[i], exact[i]));
                    maxLocal = Math.Max(maxLocal, Rotations.Angle(q, locals[i]));
                }
                Release(j, p);
            }
            return worst;

            // After joint j: its parent's tracks once j was the parent's last child, and j's own when it has none.
            void Release(int j, int p)
            {
                if (p >= 0 && lastChild[p] == j)
                    truth[p] = played[p] = null!;
                if (lastChild[j] < 0)
                    truth[j] = played[j] = null!;
            }
        }

        /// <summary>Per frame, the rotation halfway between the two: keyed there, a curve starts each
        /// segment with half its ancestors' error against either bound, which measured 4-6 % fewer keys
        /// than keying on the world target (simulated takes at 0.5°).</summary>
        private static Quaternion[] Halfway(Quaternion[] a, Quaternion[] b)
        {
            var h = new Quaternion[a.Length];
            for (int i = 0; i < h.Length; i++)
                h[i] = Quaternion.Slerp(a[i], Quaternion.Dot(a[i], b[i]) < 0f ? Quaternion.Negate(b[i]) : b[i], 0.5f);
            return h;
        }
    }
}
