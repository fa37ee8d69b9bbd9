// Merges a model's buffers into one the way SharpGLTF's ModelRoot.MergeBuffers does (the same layout, so the
// same file), copying each view once into the final array, and on a long take while the views are made, so a
// view's own buffer goes as soon as it is copied: MergeBuffers holds the old buffers, a List<byte> of the
// merged size, a copy of each view and the merged array at once (3-4 times a long take's animation bytes).
using System;
using System.Collections.Generic;
using System.Linq;
using System.Reflection;
using SharpGLTF.Schema2;
using GltfBuffer = SharpGLTF.Schema2.Buffer;

namespace KinectMocap.Gltf
{
    internal sealed class GlbBufferMerge
    {
        // SharpGLTF has no public way to point a view at another buffer: the fields MergeBuffers sets
        // (BufferView._buffer, _byteOffset, _byteLength; ModelRoot._buffers), as named in SharpGLTF 1.0.7.
        private const BindingFlags Private = BindingFlags.Instance | BindingFlags.NonPublic;
        private static readonly FieldInfo? ViewBuffer = typeof(BufferView).GetField("_buffer", Private);
        private static readonly FieldInfo? ViewOffset = typeof(BufferView).GetField("_byteOffset", Private);
        private static readonly FieldInfo? ViewLength = typeof(BufferView).GetField("_byteLength", Private);
        private static readonly FieldInfo? Buffers = typeof(ModelRoot).GetField("_buffers", Private);

        private readonly byte[] _merged;
        // Byte offset in _merged of view i (views the model has and views planned, in creation order).
        private readonly int[] _offsets;
        private readonly int[] _lengths;
        // The merged array's buffer index while views are absorbed, and how many views are in it.
        private readonly int _bufferIndex;
        private int _absorbed;

        private GlbBufferMerge(ModelRoot model, int[] lengths)
        {
            _lengths = lengths;
            _offsets = Layout(lengths, out int total);
            _merged = new byte[total];
            _bufferIndex = model.LogicalBuffers.Count;
            model.UseBuffer(_merged);
        }

        /// <summary>Whether this SharpGLTF has the fields the merge sets (a test holds it to true).</summary>
        internal static bool InPlaceSupported =>
            ViewBuffer?.FieldType == typeof(int) && ViewOffset?.FieldType == typeof(int?) && ViewLength?.FieldType == typeof(int)
            && Buffers != null && typeof(IList<GltfBuffer>).IsAssignableFrom(Buffers.FieldType);

        /// <summary>One buffer holding every view, laid out as MergeBuffers lays it out: views by size, largest
        /// first (ties in view order), each at a multiple of 4 bytes, the whole padded to 4. Falls back to
        /// MergeBuffers itself on a SharpGLTF without the expected fields.</summary>
        public static void Merge(ModelRoot model)
        {
            var merge = Begin(model, Array.Empty<int>());
            if (merge == null)
                model.MergeBuffers();
            else
                merge.Finish(model);
        }

        /// <summary>Starts a merge of the model's views and of views still to be made, of
        /// <paramref name="plannedBytes"/> bytes each in the order they will be made: the merged array is made
        /// now, and <see cref="Absorb"/> moves each new view into it. Null where the merge cannot be done in place
        /// (<see cref="Merge"/> then falls back to MergeBuffers) or there is nothing to merge.</summary>
        public static GlbBufferMerge? Begin(ModelRoot model, IReadOnlyList<int> plannedBytes)
        {
            var lengths = model.LogicalBufferViews.Select(v => v.Content.Count).Concat(plannedBytes).ToArray();
            if (lengths.Length <= 1 || !InPlaceSupported)
                return null;
            var merge = new GlbBufferMerge(model, lengths);
            merge.Absorb(model);
            return merge;
        }

        /// <summary>Copies the views made since the last call into the merged array, points them at it and
        /// drops their own buffers (the model's last ones: a view made since is the only user of each).</summary>
        public void Absorb(ModelRoot model)
        {
            var views = model.LogicalBufferViews;
            if (views.Count > _lengths.Length)
                throw new InvalidOperationException($"{views.Count} buffer views where {_lengths.Length} were planned");
            for (; _absorbed < views.Count; _absorbed++)
            {
                var view = views[_absorbed];
                var content = view.Content;
                if (content.Count != _lengths[_absorbed])
                    throw new InvalidOperationException($"buffer view {_absorbed} has {content.Count} bytes where {_lengths[_absorbed]} were planned");
                Array.Copy(content.Array!, content.Offset, _merged, _offsets[_absorbed], content.Count);
                ViewBuffer!.SetValue(view, _bufferIndex);
                ViewLength!.SetValue(view, content.Count);
                ViewOffset!.SetValue(view, (int?)_offsets[_absorbed]);
            }
            // Buffers made after the merged one belong to views absorbed just now.
            var buffers = (IList<GltfBuffer>)Buffers!.GetValue(model)!;
            while (buffers.Count > _bufferIndex + 1)
                buffers.RemoveAt(buffers.Count - 1);
        }

        /// <summary>Absorbs what is left and makes the merged array the model's only buffer, as MergeBuffers leaves it.</summary>
        public void Finish(ModelRoot model)
        {
            Absorb(model);
            if (_absorbed != _lengths.Length)
                throw new InvalidOperationException($"{_absorbed} buffer views where {_lengths.Length} were planned");
            var buffers = (IList<GltfBuffer>)Buffers!.GetValue(model)!;
            buffers.Clear();
            model.UseBuffer(_merged);
            foreach (var view in model.LogicalBufferViews)
                ViewBuffer!.SetValue(view, 0);
        }

        /// <summary>MergeBuffers' layout of views of these lengths: offsets and the padded total.</summary>
        private static int[] Layout(int[] lengths, out int total)
        {
            var order = Enumerable.Range(0, lengths.Length).OrderByDescending(i => lengths[i]).ToArray();
            var offsets = new int[lengths.Length];
            long end = 0;
            foreach (int i in order)
            {
                offsets[i] = (int)Align4(end);
                end = offsets[i] + (long)lengths[i];
            }
            if (Align4(end) >= int.MaxValue)
                throw new InvalidOperationException("Can't merge a buffer larger than 2Gb");
            total = (int)Align4(end);
            return offsets;
        }

        private static long Align4(long n) => (n + 3) & ~3L;
    }
}
