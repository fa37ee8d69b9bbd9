// The frames the bake's pick reads from a take: the ones the edits keep, mapped to Kinect v2, each made
// when it is asked for (ClipBaker's Trim and ToKinectV2 make whole recordings of them).

namespace KinectMocap
{
    internal sealed class PickInput : IFrameSequence
    {
        private readonly IFrameSequence _take;
        // Take frame of each frame here; null for all of them.
        private readonly int[]? _kept;
        private readonly bool _fromAzure;
        private readonly BodyFrame _azure;

        private PickInput(IFrameSequence take, int[]? kept, bool fromAzure)
        {
            _take = take;
            _kept = kept;
            _fromAzure = fromAzure;
            _azure = new BodyFrame(take.JointSet, 1);
        }

        /// <summary>The take's frames as ClipBaker.ToKinectV2(ClipBaker.Trim(take, edits)) has them, with the
        /// same errors: every frame trimmed away, a joint set that cannot be baked.</summary>
        public static IFrameSequence Of(IFrameSequence take, EditList? edits)
        {
            int[]? kept = null;
            if (edits != null)
            {
                kept = edits.KeptFrames(take.Count);
                if (kept.Length == take.Count)
                    kept = null;
                else if (kept.Length == 0)
                    throw new MocapFormatException("the edits trim away every frame", take.SourceName);
            }
            bool azure = take.JointSet == JointSets.AzureKinect;
            if (!azure && take.JointSet != JointSets.KinectV2)
                throw new MocapFormatException($"joint set {take.JointSet} cannot be baked (Kinect v2 or Azure Kinect)", take.SourceName);
            return kept == null && !azure ? take : new PickInput(take, kept, azure);
        }

        public JointSet JointSet => JointSets.KinectV2;

        public FrameRate NominalRate => _take.NominalRate;

        public string SourceName => _take.SourceName;

        public int Count => _kept?.Length ?? _take.Count;

        public long Timestamp(int index) => _take.Timestamp(TakeFrame(index));

        public BodyFrame Get(int index, BodyFrame scratch)
        {
            if (!_fromAzure)
                return _take.Get(TakeFrame(index), scratch);
            AzureKinectMapping.ToKinectV2(_take.Get(TakeFrame(index), _azure), scratch);
            return scratch;
        }

        private int TakeFrame(int index) => _kept != null ? _kept[index] : index;
    }
}
