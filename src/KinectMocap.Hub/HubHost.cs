// Builds and starts the hub's ASP.NET Core host: Kestrel with an HTTP/1.1 endpoint (gRPC-Web) and an
// optional h2c endpoint (HTTP/2 gRPC), the token check, message-size limits and the FrameHub behind them.
// Used by Program and, in-process on loopback with free ports, by the tests and benchmarks.
using System;
using System.Net;
using System.Threading;
using System.Threading.Tasks;
using Microsoft.AspNetCore.Builder;
using Microsoft.AspNetCore.Hosting;
using Microsoft.AspNetCore.Server.Kestrel.Core;
using Microsoft.Extensions.DependencyInjection;
using Microsoft.Extensions.Hosting;
using Microsoft.Extensions.Logging;

namespace KinectMocap.Hub
{
    internal sealed class HubHost : IAsyncDisposable
    {
        private readonly WebApplication _app;

        private HubHost(WebApplication app, FrameHub hub, Uri web, Uri? h2c)
        {
            _app = app;
            Hub = hub;
            WebAddress = web;
            H2cAddress = h2c;
        }

        public FrameHub Hub { get; }

        /// <summary>The bound gRPC-Web (HTTP/1.1) address, with the real port when 0 was asked for.</summary>
        public Uri WebAddress { get; }

        /// <summary>The bound h2c (HTTP/2) address, or null.</summary>
        public Uri? H2cAddress { get; }

        /// <summary>Validates the options and starts listening.</summary>
        /// <param name="fuser">The fusion seam; null for the core fuser built from the options (--rig, --policy).</param>
        /// <exception cref="ArgumentException">Options that are unsafe or make no sense.</exception>
        public static async Task<HubHost> StartAsync(HubOptions options, IFrameFuser? fuser = null, CancellationToken cancellation = default)
        {
            options.Validate();
            var webEndpoint = HubOptions.Endpoint(options.WebUrl);
            var h2cEndpoint = options.H2cUrl != null ? HubOptions.Endpoint(options.H2cUrl) : null;
            // The VMC avatar is loaded first, so a bad --vmc-avatar refuses the hub before any take is opened.
            var vmcOut = HubVmcOut.Create(options);
            string? fusionPolicy = fuser == null && options.RigPath != null ? (options.Policy == FusionPolicy.Weighted ? "weighted" : "face-vote") : null;
            var recorder = options.RecordDirectory != null ? new HubRecorder(options.RecordDirectory, fusionPolicy) : null;
            var hub = new FrameHub(options, fuser ?? DefaultFuser(options), recorder, new HubClock(), vmcOut);

            var builder = WebApplication.CreateBuilder(new WebApplicationOptions { Args = Array.Empty<string>() });
            builder.Logging.ClearProviders();
            builder.Logging.SetMinimumLevel(LogLevel.Warning);
            if (options.Logging)
                builder.Logging.AddSimpleConsole(o => o.SingleLine = true);
            if (options.LogSink != null)
                builder.Logging.AddProvider(options.LogSink);
            ListenOptions? web = null, h2c = null;
            builder.WebHost.ConfigureKestrel(kestrel =>
            {
                kestrel.AddServerHeader = false;
                // No body limit here: gRPC's own message limit refuses an oversize request with ResourceExhausted
                // after reading its 5-byte prefix, and reads at most one message of a unary call. Kestrel's
                // limit failed such calls mid-read with Unknown and a logged stack trace.
                kestrel.Limits.MaxRequestBodySize = null;
                kestrel.Listen(webEndpoint, listen =>
                {
                    listen.Protocols = HttpProtocols.Http1;
                    web = listen;
                });
                if (h2cEndpoint != null)
                {
                    kestrel.Listen(h2cEndpoint, listen =>
                    {
                        listen.Protocols = HttpProtocols.Http2;
                        h2c = listen;
                    });
                }
            });
            builder.Services.AddSingleton(options);
            builder.Services.AddSingleton(hub);
            builder.Services.AddSingleton<TokenInterceptor>();
            builder.Services.AddGrpc(grpc =>
            {
                grpc.MaxReceiveMessageSize = options.MaxReceiveMessageBytes;
                grpc.MaxSendMessageSize = 4 * 1024 * 1024;
                grpc.EnableDetailedErrors = false;
                grpc.Interceptors.Add<TokenInterceptor>();
            });

            var app = builder.Build();
            var offenders = new OffenderLog(app.Services.GetRequiredService<ILoggerFactory>().CreateLogger("KinectMocap.Hub"), hub.Clock);
            var sizeGuard = new MessageSizeGuard(options.MaxReceiveMessageBytes, offenders);
            app.UseGrpcWeb();
            app.Use((context, next) => sizeGuard.InvokeAsync(context, next));
            app.MapGrpcService<MocapHubService>().EnableGrpcWeb();
            app.MapGet("/", () => "kinectmocap-hub: gRPC service kinectmocap.v1.MocapHub (gRPC-Web on this endpoint)");
            try
            {
                await app.StartAsync(cancellation).ConfigureAwait(false);
            }
            catch
            {
                await app.DisposeAsync().ConfigureAwait(false);
                hub.Dispose();
                throw;
            }
            // Kestrel writes the bound endpoint (the real port for port 0) back into its ListenOptions.
            return new HubHost(app, hub, Address(web!.IPEndPoint!), h2c != null ? Address(h2c.IPEndPoint!) : null);
        }

        /// <summary>The core fuser with the options' rig (a bad rig file throws MocapFormatException).</summary>
        public static CoreFuser DefaultFuser(HubOptions options) =>
            new CoreFuser(options.ReferenceSensor, options.RigPath != null && System.IO.File.Exists(options.RigPath) ? RigCalibrationFile.Load(options.RigPath) : null,
                options.Policy, null, options.FusionWaitMs * TimeSpan.TicksPerMillisecond);

        private static Uri Address(IPEndPoint endpoint)
        {
            var address = endpoint.Address;
            if (address.Equals(IPAddress.Any))
                address = IPAddress.Loopback;
            else if (address.Equals(IPAddress.IPv6Any))
                address = IPAddress.IPv6Loopback;
            return new Uri($"http://{new IPEndPoint(address, endpoint.Port)}");
        }

        public Task WaitForShutdownAsync() => _app.WaitForShutdownAsync();

        public async ValueTask DisposeAsync()
        {
            try
            {
                using var timeout = new CancellationTokenSource(TimeSpan.FromSeconds(5));
                await _app.StopAsync(timeout.Token).ConfigureAwait(false);
            }
            finally
            {
                await _app.DisposeAsync().ConfigureAwait(false);
                Hub.Dispose();
            }
        }
    }
}
