// A whole take's solved poses in flat arrays, only for the bones the solver moves: about 1 KB a frame
// for the mannequin's 22 bones, where a HumanoidPose object per frame is 2.8 KB (55 bones, 4 arrays).
using System;
using System.Collections.Generic;
using System.Numerics;

namespace KinectMocap
{
    /// <summary>Frame-major storage (frame i, bone slot s at i * bones + s) of what the solver writes into a
    /// <see cref="HumanoidPose"/>: local and world rotation, world position and confidence of each solved
    /// bone, the hips position and the valid flag. Every other entry of a pose the solver leaves at its
    /// initial value, so <see cref="Get"/> into a fresh pose gives back the pose that was <see cref="Set"/>.</summary>
    internal sealed class PoseStore
    {
        private readonly HumanBone[] _bones;
        private readonly int[] _slot = new int[HumanBones.Count];
        private readonly Quaternion[] _local;
        // Null until AllocateWorld when the store was made without them (a solve whose rotation smoothing
        // recomputes them), and again once ReleaseAllButReduced has run.
        private Quaternion[]? _world;
        private Vector3[]? _positions;
        // Null once ReleaseAllButReduced has run (the reducer reads only the local rotations and the hips).
        private float[]? _confidence;
        private readonly Vector3[] _hips;
        private readonly bool[] _valid;

        /// <param name="world">Whether the world rotations and positions are stored from the start. Without,
        /// <see cref="Set"/> and <see cref="Get"/> skip them until <see cref="AllocateWorld"/>: for a solve
        /// whose rotation smoothing recomputes them on every frame before anything reads them (0.6 KB a frame
        /// not held during the solve).</param>
        public PoseStore(IReadOnlyList<HumanBone> bones, int frames, bool world = true)
        {
            if (frames < 0)
                throw new ArgumentOutOfRangeException(nameof(frames));
            _bones = new HumanBone[bones.Count];
            for (int b = 0; b < _slot.Length; b++)
                _slot[b] = -1;
            for (int s = 0; s < _bones.Length; s++)
            {
                _bones[s] = bones[s];
                _slot[(int)bones[s]] = s;
            }
            long size = (long)frames * _bones.Length;
            if (size > int.MaxValue)
                throw new ArgumentOutOfRangeException(nameof(frames), $"{frames} frames of {_bones.Length} bones do not fit one array");
            Count = frames;
            _local = new Quaternion[size];
            _confidence = new float[size];
            _hips = new Vector3[frames];
            _valid = new bool[frames];
            if (world)
                AllocateWorld();
        }

        public int Count { get; }

        /// <summary>Bytes a frame takes here with every part stored, for the memory figures.</summary>
        public int BytesPerFrame => _bones.Length * (16 + 16 + 12 + 4) + 12 + 1;

        /// <summary>The bone's local rotation on frame <paramref name="frame"/>; identity (a fresh pose's)
        /// for a bone the solver does not move.</summary>
        public Quaternion LocalRotation(int frame, HumanBone bone)
        {
            int s = _slot[(int)bone];
            return s < 0 ? Quaternion.Identity : _local[frame * _bones.Length + s];
        }

        public Vector3 HipsPosition(int frame) => _hips[frame];

        /// <summary>Stores frame <paramref name="frame"/> of <paramref name="pose"/> (its world rotations and
        /// positions only once they are stored, see the constructor).</summary>
        public void Set(int frame, HumanoidPose pose)
        {
            var confidence = Confidences();
            int at = frame * _bones.Length;
            for (int s = 0; s < _bones.Length; s++)
            {
                int b = (int)_bones[s];
                _local[at + s] = pose.LocalRotations[b];
                confidence[at + s] = pose.Confidence[b];
            }
            if (_world != null && _positions != null)
                for (int s = 0; s < _bones.Length; s++)
                {
                    int b = (int)_bones[s];
                    _world[at + s] = pose.WorldRotations[b];
                    _positions[at + s] = pose.WorldPositions[b];
                }
            _hips[frame] = pose.HipsPosition;
            _valid[frame] = pose.IsValid;
        }

        /// <summary>Writes frame <paramref name="frame"/> into <paramref name="into"/>: the solved bones, hips
        /// and valid flag. Other bones are not touched (a pose reused from frame to frame keeps them at their
        /// initial values as long as only stored poses are written into it); nor are the world rotations and
        /// positions while they are not stored.</summary>
        public void Get(int frame, HumanoidPose into)
        {
            var confidence = Confidences();
            int at = frame * _bones.Length;
            for (int s = 0; s < _bones.Length; s++)
            {
                int b = (int)_bones[s];
                into.LocalRotations[b] = _local[at + s];
                into.Confidence[b] = confidence[at + s];
            }
            if (_world != null && _positions != null)
                for (int s = 0; s < _bones.Length; s++)
                {
                    int b = (int)_bones[s];
                    into.WorldRotations[b] = _world[at + s];
                    into.WorldPositions[b] = _positions[at + s];
                }
            into.HipsPosition = _hips[frame];
            into.IsValid = _valid[frame];
        }

        /// <summary>Every frame as its own pose (2.8 KB each): for callers that want the array.</summary>
        public HumanoidPose[] ToPoses()
        {
            var poses = new HumanoidPose[Count];
            for (int i = 0; i < poses.Length; i++)
                Get(i, poses[i] = new HumanoidPose());
            return poses;
        }

        /// <summary>The local rotations of slot <paramref name="slot"/> (bone <see cref="BoneAt"/>) on every frame.</summary>
        public void CopyLocalTrack(int slot, Quaternion[] into)
        {
            for (int i = 0; i < Count; i++)
                into[i] = _local[i * _bones.Length + slot];
        }

        public void SetLocal(int frame, int slot, Quaternion local) => _local[frame * _bones.Length + slot] = local;

        public float Confidence(int frame, int slot) => Confidences()[frame * _bones.Length + slot];

        /// <summary>Starts storing the world rotations and positions (zero until <see cref="Set"/>); nothing when
        /// they are stored already.</summary>
        public void AllocateWorld()
        {
            Confidences();
            if (_world != null)
                return;
            _world = new Quaternion[_local.Length];
            _positions = new Vector3[_local.Length];
        }

        /// <summary>Lets go of the world rotations, world positions and confidences (about 700 bytes a frame
        /// of the mannequin's 1 KB), keeping what <see cref="ClipBaker.Reduce"/> reads: the local rotations
        /// and the hips. For a caller that reduces next and then drops the poses (the CLI's glb bake);
        /// <see cref="Get"/>, <see cref="Set"/> and <see cref="Confidence"/> throw afterwards.</summary>
        public void ReleaseAllButReduced()
        {
            _world = null;
            _positions = null;
            _confidence = null;
        }

        private float[] Confidences() =>
            _confidence ?? throw new InvalidOperationException("the poses' world rotations and positions were released for the reducer");

        public int BoneCount => _bones.Length;

        public HumanBone BoneAt(int slot) => _bones[slot];
    }
}
