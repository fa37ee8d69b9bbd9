// The hub's recorded fused take says how it was fused, as `kinectmocap fuse` does: bake skips the single-sensor
// turn-around correction for a weighted fused take, whose labels fusion has settled, and keeps it for one sensor's
// frames passed through.
using System;
using System.IO;
using System.Linq;
using KinectMocap.Hub;
using NUnit.Framework;

namespace KinectMocap.Network.Tests
{
    public sealed class HubRecorderPolicyTests
    {
        [TestCase("weighted")]
        [TestCase("face-vote")]
        [TestCase(null)]
        public void TheFusedTake_CarriesTheFusionPolicy_AndOnlyIt(string? policy)
        {
            string dir = Path.Combine(Path.GetTempPath(), "kinectmocap-hub-policy-" + Guid.NewGuid().ToString("N"));
            try
            {
                var frames = TestTakes.Simulate(1, 2);
                using (var recorder = new HubRecorder(dir, policy))
                {
                    foreach (var frame in frames)
                        recorder.Fused(frame);
                }
                var file = Directory.GetFiles(dir, "*-fused.kmtake").Single();
                using var reader = new TakeReader(file);
                var properties = reader.Header.Properties;
                Assert.That(properties["source"], Is.EqualTo("kinectmocap-hub"));
                if (policy == null)
                    Assert.That(properties.ContainsKey("fusion.policy"), Is.False, "one sensor passed through is not fused");
                else
                    Assert.That(properties["fusion.policy"], Is.EqualTo(policy));
            }
            finally
            {
                if (Directory.Exists(dir))
                    Directory.Delete(dir, true);
            }
        }
    }
}
