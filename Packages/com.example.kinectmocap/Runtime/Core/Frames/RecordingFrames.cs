// A recording's frame list as an IFrameSequence: its own frames, nothing copied.
namespace KinectMocap
{
    internal sealed class RecordingFrames : IFrameSequence
    {
        private readonly BodyRecording _recording;

        public RecordingFrames(BodyRecording recording)
        {
            _recording = recording;
        }

        public JointSet JointSet => _recording.JointSet;

        public FrameRate NominalRate => _recording.NominalRate;

        public string SourceName => _recording.SourceName;

        public int Count => _recording.Frames.Count;

        public long Timestamp(int index) => _recording.Frames[index].Timestamp;

        public BodyFrame Get(int index, BodyFrame scratch) => _recording.Frames[index];
    }
}
