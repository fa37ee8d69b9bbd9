// Frames in time order, read one at a time: a recording's list, or a take kept encoded (PackedTake) that
// decodes a frame when it is asked for, so a bake need not hold the whole take as frame objects.
namespace KinectMocap
{
    internal interface IFrameSequence
    {
        JointSet JointSet { get; }

        FrameRate NominalRate { get; }

        string SourceName { get; }

        int Count { get; }

        /// <summary>Frame <paramref name="index"/>'s timestamp (100-ns ticks), without reading the frame.</summary>
        long Timestamp(int index);

        /// <summary>Frame <paramref name="index"/>: the stored frame itself, or the frame decoded into
        /// <paramref name="scratch"/> and that returned. Either way the caller only reads it, and only until it
        /// passes the same scratch again.</summary>
        BodyFrame Get(int index, BodyFrame scratch);
    }
}
