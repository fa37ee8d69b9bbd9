// The `--weights view|measured` option that `fuse` and `evaluate --sensors` share: how weighted fusion weighs
// each sensor's joints (FusionSettings.MeasureNoise).
using System.CommandLine;

namespace KinectMocap.Cli
{
    internal static class WeightsOption
    {
        public const string View = "view";
        public const string Measured = "measured";

        public static Option<string> Create()
        {
            var option = new Option<string>("--weights")
            {
                Description = "With weighted fusion, how each sensor's joints are weighed: measured (default) by the inverse of each " +
                              "sensor's noise as measured on the person, per view from front to back (its recorded frames' jerk beyond " +
                              "the motion the other sensors see, normalised for distance), the view rule until the current view has " +
                              "been measured for about half a second; view by the person's facing (front 1, side-on 0.6, back 0.3) " +
                              "and distance alone, as before 2026-12-18 (Documentation~/fusion.md).",
                DefaultValueFactory = _ => Measured,
                HelpName = "measured|view",
            };
            option.AcceptOnlyFromAmong(View, Measured);
            return option;
        }

        /// <summary>The fusion settings for the option's value.</summary>
        public static FusionSettings Settings(string value) => new FusionSettings { MeasureNoise = value != View };
    }
}
