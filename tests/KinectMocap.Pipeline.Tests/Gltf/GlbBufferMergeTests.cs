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

        /// <summary>The exporter's way on a long take: the views planned up front, each absorbed into the merged
        /// buffer as it is made (its own buffer dropped then), the rest at the end.</summary>
        [Test]
        public void Merge_while_the_views_are_made_writes_the_bytes_of_MergeBuffers()
        {
            var expected = Model();
            expected.MergeBuffers();
            var actual = ModelRoot.CreateModel();
            AddViews(actual, 0, 2);
            var merge = GlbBufferMerge.Begin(actual, new[] { 3 * 4, 16 * 4, 1 * 4, 40 * 4, 7 * 4, 3, 5 });
            Assert.That(merge, Is.Not.Null);
            for (int a = 2; a < Sizes.Length; a++)
            {
                AddViews(actual, a, a + 1);
                merge!.Absorb(actual);
                Assert.That(actual.LogicalBuffers.Count, Is.EqualTo(3), "the two first views' buffers and the merged one");
            }
            AddOddViews(actual);
            merge!.Finish(actual);

            Assert.That(actual.LogicalBuffers.Count, Is.EqualTo(1));
            Assert.That(Glb(actual), Is.EqualTo(Glb(expected)));
        }

        [Test]
        public void A_view_of_another_size_than_planned_is_refused()
        {
            var model = ModelRoot.CreateModel();
            var merge = GlbBufferMerge.Begin(model, new[] { 8, 12 })!;
            AddViews(model, 0, 1);
            Assert.That(() => merge.Absorb(model), Throws.InvalidOperationException);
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

        private static readonly int[] Sizes = { 7, 16, 3, 16, 1, 40, 7 };

        /// <summary>Views in separate buffers, of sizes that tie, come in no order and need padding between
        /// them (views of 3 and 5 bytes), each float of accessor a set to a + 1.</summary>
        private static ModelRoot Model()
        {
            var model = ModelRoot.CreateModel();
            AddViews(model, 0, Sizes.Length);
            AddOddViews(model);
            return model;
        }

        /// <summary>Accessors <paramref name="from"/> to <paramref name="to"/> - 1 of <see cref="Sizes"/> floats,
        /// each in a view and buffer of its own.</summary>
        private static void AddViews(ModelRoot model, int from, int to)
        {
            for (int a = from; a < to; a++)
            {
                var view = model.CreateBufferView(Sizes[a] * 4);
                var accessor = model.CreateAccessor("a" + a);
                accessor.SetData(view, 0, Sizes[a], new SharpGLTF.Memory.AttributeFormat(DimensionType.SCALAR, EncodingType.FLOAT, false));
                var values = accessor.AsScalarArray();
                for (int i = 0; i < Sizes[a]; i++)
                    values[i] = a + 1f;
                accessor.UpdateBounds();
            }
        }

        private static void AddOddViews(ModelRoot model)
        {
            foreach (int bytes in new[] { 3, 5 })
                ((System.Span<byte>)model.CreateBufferView(bytes).Content).Fill(0xAB);
        }

        private static byte[] Glb(ModelRoot model)
        {
            using var stream = new MemoryStream();
            model.WriteGLB(stream);
            return stream.ToArray();
        }
    }
}
