// The glb writer's own buffer merge writes the bytes SharpGLTF's MergeBuffers writes, and this SharpGLTF
// still has the fields it sets (otherwise it falls back to MergeBuffers, correct but 3-4 times the memory).
using System.IO;
using KinectMocap.Gltf;
using NUnit.Framework;
using SharpGLTF.Schema2;

namespace KinectMocap.Pipeline.Tests
{
    public sealed class GlbBufferMergeTests
    {
        [Test]
        public void The_fields_the_merge_sets_are_there()
        {
            Assert.That(GlbBufferMerge.InPlaceSupported, Is.True, "SharpGLTF's BufferView/ModelRoot fields changed: the merge falls back to MergeBuffers");
        }

        [Test]
        public void Merge_writes_the_bytes_of_MergeBuffers()
        {
            var expected = Model();
            expected.MergeBuffers();
            var actual = Model();
            GlbBufferMerge.Merge(actual);

            Assert.That(actual.LogicalBuffers.Count, Is.EqualTo(1));
            Assert.That(Glb(actual), Is.EqualTo(Glb(expected)));
        }

        [Test]
        public void Merged_views_read_back_their_own_bytes()
        {
            var model = Model();
            GlbBufferMerge.Merge(model);
            var read = ModelRoot.ReadGLB(new MemoryStream(Glb(model)));
            // Each accessor of Model() holds its own index + 1 in every float.
            for (int a = 0; a < read.LogicalAccessors.Count; a++)
                foreach (float v in read.LogicalAccessors[a].AsScalarArray())
                    Assert.That(v, Is.EqualTo(a + 1f), $"accessor {a}");
        }

        /// <summary>Views in separate buffers, of sizes that tie, come in no order and need padding between
        /// them (views of 3 and 5 bytes), each float of accessor a set to a + 1.</summary>
        private static ModelRoot Model()
        {
            var model = ModelRoot.CreateModel();
            var sizes = new[] { 7, 16, 3, 16, 1, 40, 7 };
            for (int a = 0; a < sizes.Length; a++)
            {
                var view = model.CreateBufferView(sizes[a] * 4);
                var accessor = model.CreateAccessor("a" + a);
                accessor.SetData(view, 0, sizes[a], new SharpGLTF.Memory.AttributeFormat(DimensionType.SCALAR, EncodingType.FLOAT, false));
                var values = accessor.AsScalarArray();
                for (int i = 0; i < sizes[a]; i++)
                    values[i] = a + 1f;
                accessor.UpdateBounds();
            }
            foreach (int bytes in new[] { 3, 5 })
                ((System.Span<byte>)model.CreateBufferView(bytes).Content).Fill(0xAB);
            return model;
        }

        private static byte[] Glb(ModelRoot model)
        {
            using var stream = new MemoryStream();
            model.WriteGLB(stream);
            return stream.ToArray();
        }
    }
}
