// Writes a baked take (or the unreduced solved poses) as a glTF 2.0 binary: the avatar's
// skeleton as a skin, optionally a stick-figure mesh on it, and one animation, so a take opens
// in Blender or a browser viewer. Capture space goes back to glTF's right-handed +Y-up here.
using System;
using System.Collections.Generic;
using System.Numerics;
using SharpGLTF.Schema2;

namespace KinectMocap.Gltf
{
    public static class GltfClipExporter
    {
        /// <summary>Writes <paramref name="clip"/> to <paramref name="path"/> (.glb). Every joint of the
        /// avatar's skeleton becomes a node with its rest local transform; each bone with rotation
        /// curves gets a rotation channel, each with position curves (the hips) a translation channel.
        /// Scale curves are not written. Linear (the default) samples the curves at every solved frame
        /// of the clip (<see cref="BakedClip.FrameTimes"/>, the frames its error bound holds on), so a
        /// viewer shows exactly the curves there and slerps between; CubicSpline writes the curves' own
        /// keys.</summary>
        public static void Export(BakedClip clip, string path, GltfExportOptions? options = null)
        {
            if (clip == null)
                throw new ArgumentNullException(nameof(clip));
            if (path == null)
                throw new ArgumentNullException(nameof(path));
            options ??= new GltfExportOptions();
            var model = ModelRoot.CreateModel();
            var merge = AddClip(model, clip, options);
            Save(model, path, merge);
        }

        /// <summary>The rig and the clip's channels (a method of its own: the last channel's keys are garbage
        /// before <see cref="Save"/> merges the buffers, in a Debug build too). Linear channels go into the merged
        /// buffer as they are made (the merge returned, for Save to finish).</summary>
        private static GlbBufferMerge? AddClip(ModelRoot model, BakedClip clip, GltfExportOptions options)
        {
            var avatar = clip.Avatar;
            var rig = new GltfRig(model, avatar, options.StickFigure);
            Animation? animation = null;
            Animation Use() => animation ??= model.CreateAnimation(options.AnimationName ?? avatar.Name);
            bool linear = options.Interpolation == GltfInterpolation.Linear;
            var times = linear ? FrameTimes(clip) : Array.Empty<float>();
            var merge = linear ? GlbBufferMerge.Begin(model, LinearViewBytes(clip, times.Length)) : null;

            for (int b = 0; b < HumanBones.Count; b++)
            {
                var bone = (HumanBone)b;
                if (!avatar.IsMapped(bone))
                    continue;
                var node = rig.Nodes[avatar.GetJoint(bone)];
                var rot = Group(clip, bone, CurveProperty.RotationX, 4);
                var pos = Group(clip, bone, CurveProperty.PositionX, 3);
                if (linear)
                {
                    if (rot != null)
                        Use().CreateRotationChannel(node, SampledRotations(clip, bone, times), true);
                    if (pos != null)
                    {
                        var keys = new Dictionary<float, Vector3>(times.Length);
                        foreach (float t in times)
                            keys[t] = CaptureSpace.ToRightHandedYUp(clip.SamplePosition(bone, t));
                        Use().CreateTranslationChannel(node, keys, true);
                    }
                    merge?.Absorb(model);
                    CollectAfterChannel(times.Length);
                }
                else
                {
                    if (rot != null)
                        Use().CreateRotationChannel(node, CubicRotations(rot));
                    if (pos != null)
                        Use().CreateTranslationChannel(node, CubicPositions(pos));
                }
            }
            return merge;
        }

        /// <summary>The bytes of the buffer views the Linear channels make, in the order they are made: per
        /// animated bone, rotation times and quaternions, then translation times and vectors (4 bytes a float).</summary>
        private static List<int> LinearViewBytes(BakedClip clip, int keys)
        {
            var bytes = new List<int>();
            for (int b = 0; b < HumanBones.Count; b++)
            {
                var bone = (HumanBone)b;
                if (!clip.Avatar.IsMapped(bone))
                    continue;
                if (Group(clip, bone, CurveProperty.RotationX, 4) != null)
                    bytes.AddRange(new[] { 4 * keys, 16 * keys });
                if (Group(clip, bone, CurveProperty.PositionX, 3) != null)
                    bytes.AddRange(new[] { 4 * keys, 12 * keys });
            }
            return bytes;
        }

        /// <summary>Writes a solved take's poses, unreduced, one LINEAR key per solved frame at its own
        /// time (dropped frames stay gaps): the bones the solver moved get rotations, the hips their
        /// position relative to their transform parent at rest, as ClipBaker bakes it.
        /// <see cref="GltfExportOptions.Interpolation"/> is ignored.</summary>
        public static void Export(SolvedTake take, string path, GltfExportOptions? options = null)
        {
            if (take == null)
                throw new ArgumentNullException(nameof(take));
            if (path == null)
                throw new ArgumentNullException(nameof(path));
            if (take.FrameCount == 0)
                throw new ArgumentException("the solved take has no frames", nameof(take));
            options ??= new GltfExportOptions();
            var avatar = take.Avatar;
            var sk = avatar.Skeleton;
            var model = ModelRoot.CreateModel();
            var rig = new GltfRig(model, avatar, options.StickFigure);
            var animation = model.CreateAnimation(options.AnimationName ?? avatar.Name);
            int n = take.FrameCount;

            foreach (var bone in take.Bones)
            {
                var keys = new Dictionary<float, Quaternion>(n);
                var previous = Quaternion.Identity;
                for (int i = 0; i < n; i++)
                {
                    var q = Continuous(CaptureSpace.ToRightHandedYUp(take.LocalRotation(i, bone)), previous, i);
                    keys[take.Times[i]] = previous = q;
                }
                animation.CreateRotationChannel(rig.Nodes[avatar.GetJoint(bone)], keys, true);
            }

            int hips = avatar.GetJoint(HumanBone.Hips);
            int parent = sk.GetParent(hips);
            var parentPos = parent >= 0 ? sk.RestWorldPosition(parent) : Vector3.Zero;
            var parentInv = parent >= 0 ? Quaternion.Conjugate(sk.RestWorldRotation(parent)) : Quaternion.Identity;
            var hipsKeys = new Dictionary<float, Vector3>(n);
            for (int i = 0; i < n; i++)
                hipsKeys[take.Times[i]] = CaptureSpace.ToRightHandedYUp(Vector3.Transform(take.HipsPosition(i) - parentPos, parentInv));
            animation.CreateTranslationChannel(rig.Nodes[hips], hipsKeys, true);
            Save(model, path);
        }

        /// <summary>On a long take, a collection after each bone's channels: each channel leaves large arrays
        /// behind (the key dictionary, SharpGLTF's sorted copies of keys and values, tens of bytes a frame), and
        /// left to the GC's large-object budget they pile up over the 20-odd channels to more than the clip
        /// itself. About a second on a 60-minute take; nothing on a short one.</summary>
        private static void CollectAfterChannel(int frames)
        {
            if (frames >= LongTakeFrames)
                GC.Collect();
        }

        /// <summary>Frames from which the exporter collects between channels (a minute at 30 fps).</summary>
        private const int LongTakeFrames = 1800;

        /// <summary>Writes the model as SaveGLB does, in less memory on a long take: the channels'
        /// buffers merged here, in place (with more than one buffer SaveGLB works on a deep clone and merges
        /// that) and each copied once (<see cref="GlbBufferMerge"/>; with <paramref name="merge"/>, already
        /// copied as the channels were made), and the file written straight to disk
        /// rather than through a copy of it in memory. The bytes are SaveGLB's (CliBakeMemoryTests,
        /// GlbBufferMergeTests).</summary>
        private static void Save(ModelRoot model, string path, GlbBufferMerge? merge = null)
        {
            if (merge != null)
                merge.Finish(model);
            else
                GlbBufferMerge.Merge(model);
            // The channels' own buffers are garbage now, as large as the merged one: collected before the
            // write allocates, they are not resident beside it (measured: 10-minute take 101 -> 83 MB peak).
            GC.Collect();
            using var file = new System.IO.FileStream(path, System.IO.FileMode.Create, System.IO.FileAccess.Write);
            model.WriteGLB(file);
        }

        /// <summary>The clip's solved frame times (strictly increasing: the reducer refuses others).</summary>
        private static float[] FrameTimes(BakedClip clip)
        {
            var times = new float[clip.FrameTimes.Count];
            for (int i = 0; i < times.Length; i++)
                times[i] = clip.FrameTimes[i];
            return times;
        }

        private static Dictionary<float, Quaternion> SampledRotations(BakedClip clip, HumanBone bone, float[] times)
        {
            var keys = new Dictionary<float, Quaternion>(times.Length);
            var previous = Quaternion.Identity;
            for (int i = 0; i < times.Length; i++)
            {
                var q = Continuous(CaptureSpace.ToRightHandedYUp(clip.SampleRotation(bone, times[i])), previous, i);
                keys[times[i]] = previous = q;
            }
            return keys;
        }

        /// <summary><paramref name="q"/> or -q, whichever is nearer the previous key: a viewer's slerp
        /// may not take the short way between keys in opposite hemispheres.</summary>
        private static Quaternion Continuous(Quaternion q, Quaternion previous, int index) =>
            index > 0 && Quaternion.Dot(q, previous) < 0f ? Quaternion.Negate(q) : q;

        /// <summary>The <paramref name="count"/> curves from <paramref name="first"/> on, or null when the
        /// bone has none; a partial group (some components missing) is refused, since its value would be
        /// made up.</summary>
        private static BakedCurve[]? Group(BakedClip clip, HumanBone bone, CurveProperty first, int count)
        {
            var curves = new BakedCurve[count];
            int found = 0;
            for (int c = 0; c < count; c++)
                if (clip.TryGetCurve(bone, first + c, out curves[c]))
                    found++;
            if (found == 0)
                return null;
            if (found < count)
                throw new ArgumentException($"bone {bone} has {found} of the {count} curves from {first}; a glTF channel needs them all");
            return curves;
        }

        private static Dictionary<float, (Quaternion TangentIn, Quaternion Value, Quaternion TangentOut)> CubicRotations(BakedCurve[] c)
        {
            var times = HermiteKeys.UnionTimes(c);
            var keys = new Dictionary<float, (Quaternion, Quaternion, Quaternion)>(times.Length);
            var v = new float[4];
            var a = new float[4];
            var b = new float[4];
            foreach (float t in times)
            {
                for (int i = 0; i < 4; i++)
                    HermiteKeys.At(c[i], t, out v[i], out a[i], out b[i]);
                // The reflection is linear in the components, so tangents convert as values do.
                keys[t] = (
                    CaptureSpace.ToRightHandedYUp(new Quaternion(a[0], a[1], a[2], a[3])),
                    CaptureSpace.ToRightHandedYUp(new Quaternion(v[0], v[1], v[2], v[3])),
                    CaptureSpace.ToRightHandedYUp(new Quaternion(b[0], b[1], b[2], b[3])));
            }
            return keys;
        }

        private static Dictionary<float, (Vector3 TangentIn, Vector3 Value, Vector3 TangentOut)> CubicPositions(BakedCurve[] c)
        {
            var times = HermiteKeys.UnionTimes(c);
            var keys = new Dictionary<float, (Vector3, Vector3, Vector3)>(times.Length);
            var v = new float[3];
            var a = new float[3];
            var b = new float[3];
            foreach (float t in times)
            {
                for (int i = 0; i < 3; i++)
                    HermiteKeys.At(c[i], t, out v[i], out a[i], out b[i]);
                keys[t] = (
                    CaptureSpace.ToRightHandedYUp(new Vector3(a[0], a[1], a[2])),
                    CaptureSpace.ToRightHandedYUp(new Vector3(v[0], v[1], v[2])),
                    CaptureSpace.ToRightHandedYUp(new Vector3(b[0], b[1], b[2])));
            }
            return keys;
        }
    }
}
