// Merges a model's buffers into one the way SharpGLTF's ModelRoot.MergeBuffers does (the same layout, so the
// same file), copying each view once into the final array: MergeBuffers holds the old buffers, a List<byte> of
// the merged size, a copy of each view and the merged array at once (3-4 times a long take's animation bytes).
using System;
using System.Collections.Generic;
using System.Linq;
using System.Reflection;
using SharpGLTF.Schema2;
using GltfBuffer = SharpGLTF.Schema2.Buffer;

namespace KinectMocap.Gltf
{
    internal static class GlbBufferMerge
    {
        // SharpGLTF has no public way to point a view at another buffer: the fields MergeBuffers sets
        // (BufferView._buffer, _byteOffset, _byteLength; ModelRoot._buffers), as named in SharpGLTF 1.0.7.
        private const BindingFlags Private = BindingFlags.Instance | BindingFlags.NonPublic;
        private static readonly FieldInfo? ViewBuffer = typeof(BufferView).GetField("_buffer", Private);
        private static readonly FieldInfo? ViewOffset = typeof(BufferView).GetField("_byteOffset", Private);
        private static readonly FieldInfo? ViewLength = typeof(BufferView).GetField("_byteLength", Private);
        private static readonly FieldInfo? Buffers = typeof(ModelRoot).GetField("_buffers", Private);

        /// <summary>Whether this SharpGLTF has the fields <see cref="Merge"/> sets (a test holds it to true).</summary>
        internal static bool InPlaceSupported =>
            ViewBuffer?.FieldType == typeof(int) && ViewOffset?.FieldType == typeof(int?) && ViewLength?.FieldType == typeof(int)
            && Buffers != null && typeof(ICollection<GltfBuffer>).IsAssignableFrom(Buffers.FieldType);

        /// <summary>One buffer holding every view, laid out as MergeBuffers lays it out: views by size, largest
        /// first (ties in view order), each at a multiple of 4 bytes, the whole padded to 4. Falls back to
        /// MergeBuffers itself on a SharpGLTF without the expected fields.</summary>
        public static void Merge(ModelRoot model)
        {
            var views = model.LogicalBufferViews.OrderByDescending(v => v.Content.Count).ToArray();
            if (views.Length <= 1 || !InPlaceSupported)
            {
                model.MergeBuffers();
                return;
            }
            var offsets = new int[views.Length];
            long length = 0;
            for (int i = 0; i < views.Length; i++)
            {
                offsets[i] = (int)Align4(length);
                length = offsets[i] + (long)views[i].Content.Count;
            }
            if (Align4(length) >= int.MaxValue)
                throw new InvalidOperationException("Can't merge a buffer larger than 2Gb");
            var merged = new byte[Align4(length)];
            for (int i = 0; i < views.Length; i++)
            {
                var content = views[i].Content;
                Array.Copy(content.Array!, content.Offset, merged, offsets[i], content.Count);
                ViewBuffer!.SetValue(views[i], 0);
                ViewLength!.SetValue(views[i], content.Count);
                ViewOffset!.SetValue(views[i], (int?)offsets[i]);
            }
            // The old buffers go; the merged one becomes buffer 0, as MergeBuffers leaves it.
            ((ICollection<GltfBuffer>)Buffers!.GetValue(model)!).Clear();
            model.UseBuffer(merged);
        }

        private static long Align4(long n) => (n + 3) & ~3L;
    }
}
