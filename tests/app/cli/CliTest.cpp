// The `plumb` command line as users and scripts call it.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <csignal>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "TestSupport.h"
#include "app/cli/CliFixture.h"
#include "headset/session/SessionLog.h"
#include "report/Bcf.h"

namespace {

using namespace plumb::test;

TEST_F(Cli, SynthWritesModelAndTruth) {
  EXPECT_TRUE(std::filesystem::exists(siteDir->file("site/model.glb")));
  const QJsonObject truth = json(slurp(siteDir->file("site/truth.json")));
  EXPECT_EQ(truth.value("rooms").toArray().size(), 4);
  const QJsonObject room = truth.value("rooms").toArray().at(0).toObject();
  for (const char* key : {"id", "name", "footprint", "floor", "ceiling"})
    EXPECT_TRUE(room.contains(key)) << key;
  EXPECT_FALSE(truth.value("elements").toArray().isEmpty());
}

TEST_F(Cli, PrepareJsonHasTheFigures) {
  const QJsonObject& s = *prepareSummary;
  EXPECT_GE(s.value("workspaceCount").toInt(), 3);
  EXPECT_GT(s.value("probeCount").toInt(), 100);
  const QJsonObject points = s.value("pointsPerLevel").toObject();
  EXPECT_GT(points.value("base").toInt(), points.value("fine").toInt());
  EXPECT_GT(points.value("fine").toInt(), points.value("coarse").toInt());
  EXPECT_GT(s.value("raysCast").toDouble(), 1e5);
  EXPECT_GT(s.value("raysPerSecond").toDouble(), 0);
  const QJsonObject stages = s.value("secondsPerStage").toObject();
  for (const char* stage :
       {"import", "probes", "visibility", "workspaces", "shells", "features", "write", "total"})
    EXPECT_TRUE(stages.contains(stage)) << stage;
}

TEST_F(Cli, ProbesCsvListsEveryProbe) {
  std::ifstream in(siteDir->file("probes.csv"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "x,y,z,workspace");
  int rows = 0, kept = 0, discarded = 0;
  while (std::getline(in, line)) {
    float x, y, z;
    int w;
    ASSERT_EQ(std::sscanf(line.c_str(), "%f,%f,%f,%d", &x, &y, &z, &w), 4) << line;
    ++rows;
    (w >= 0 ? kept : discarded)++;
    EXPECT_GE(w, -1);
  }
  EXPECT_EQ(rows, prepareSummary->value("probeCandidates").toInt());
  EXPECT_GT(discarded, 0);
  EXPECT_GT(kept, 0);
}

TEST_F(Cli, InspectVerifiesTheHash) {
  const Result r = runPlumb("inspect " + siteDir->file("site.plumbpack") + " --json", *siteDir);
  ASSERT_EQ(r.status, 0) << r.err;
  const QJsonObject o = json(r.out);
  EXPECT_TRUE(o.value("verified").toBool());
  EXPECT_EQ(o.value("contentSha256").toString(), prepareSummary->value("contentSha256").toString());
  const QJsonObject manifest = o.value("manifest").toObject();
  EXPECT_EQ(manifest.value("format").toString(), "plumbpack");
  EXPECT_TRUE(manifest.value("parameters").toObject().contains("fpfhRadiusFactor"));
  EXPECT_EQ(manifest.value("source").toObject().value("name").toString(), "model.glb");
  // The lab's rooms are all different: it lists its twin rooms, none.
  ASSERT_TRUE(o.value("twins").isArray());
  EXPECT_EQ(o.value("twins").toArray().size(), 0);
  const Result text = runPlumb("inspect " + siteDir->file("site.plumbpack"), *siteDir);
  EXPECT_EQ(text.status, 0);
  EXPECT_NE(text.out.find("verified"), std::string::npos);
  EXPECT_NE(text.out.find("Twin rooms (a scan of one fits the other): 0"), std::string::npos);
}

TEST_F(Cli, ExportWritesReadablePly) {
  const Result r = runPlumb(
      "export " + siteDir->file("site.plumbpack") + " --ply " + siteDir->file("ply"), *siteDir);
  ASSERT_EQ(r.status, 0) << r.err;
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(siteDir->file("ply"))) {
    ++files;
    const std::string text = slurp(entry.path().string());
    EXPECT_EQ(text.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
    EXPECT_NE(text.find("property uint element"), std::string::npos);
    EXPECT_NE(text.find("property float nx"), std::string::npos);
  }
  EXPECT_EQ(files, 3 * prepareSummary->value("workspaceCount").toInt());
}

TEST_F(Cli, DamagedPackIsRefusedWithTheFileName) {
  const std::string bytes = slurp(siteDir->file("site.plumbpack"));
  const std::string cut = siteDir->file("cut.plumbpack");
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  const Result r = runPlumb("inspect " + cut, *siteDir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("cut.plumbpack"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("incomplete"), std::string::npos) << r.err;
}

TEST_F(Cli, BadModelIsRefusedWithTheFileNameAndNothingIsWritten) {
  const std::string model = siteDir->file("broken.ifc");
  std::ofstream(model) << "ISO-10303-21;\nHEADER;\nnot really\n";
  const Result r =
      runPlumb("prepare " + model + " -o " + siteDir->file("broken.plumbpack"), *siteDir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("broken.ifc"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(siteDir->file("broken.plumbpack")));
  const Result bad = runPlumb(
      "prepare " + siteDir->file("site/model.glb") + " -o x.plumbpack --rays abc", *siteDir);
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("--rays"), std::string::npos) << bad.err;
}

/// Reads `fd` until a line holds `text` (true) or the stream ends (false).
bool waitForLine(int fd, const std::string& text) {
  std::string seen;
  char buffer[256];
  for (ssize_t n; (n = read(fd, buffer, sizeof buffer)) > 0;) {
    seen.append(buffer, std::size_t(n));
    if (seen.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST_F(Cli, CtrlCCancelsAndLeavesNothingHalfWritten) {
  const std::string pack = siteDir->file("cancelled.plumbpack");
  int progress[2];
  ASSERT_EQ(pipe(progress), 0);
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(progress[1], STDERR_FILENO);  // the progress lines, one per stage
    close(progress[0]);
    const std::string model = siteDir->file("site/model.glb");
    execl(PLUMB_CLI, PLUMB_CLI, "prepare", model.c_str(), "-o", pack.c_str(), "--rays", "20000",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  close(progress[1]);
  // Interrupted while it casts the shells (minutes of work at 20000 rays), not before.
  ASSERT_TRUE(waitForLine(progress[0], "casting shells"));
  kill(pid, SIGINT);
  waitForLine(progress[0], "\n(never printed)\n");  // read to the end: no SIGPIPE for the child
  close(progress[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_FALSE(std::filesystem::exists(pack));
  for (const auto& entry : std::filesystem::directory_iterator(siteDir->path()))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST_F(Cli, UsageErrorsExitWithOne) {
  EXPECT_EQ(runPlumb("", *siteDir).status, 1);
  EXPECT_EQ(runPlumb("frobnicate", *siteDir).status, 1);
  EXPECT_EQ(runPlumb("prepare --no-such-option", *siteDir).status, 1);
  EXPECT_EQ(runPlumb("prepare --help", *siteDir).status, 0);
}

// One rule for every command: what is wrong with the command line exits 1, naming the option
// and giving the command's usage line; what goes wrong while running exits 2.
TEST_F(Cli, EveryUsageErrorExitsWithOneNamingTheOption) {
  const std::string model = siteDir->file("site/model.glb"), pack = siteDir->file("site.plumbpack");
  const std::string never = siteDir->file("never-written");
  const std::pair<std::string, std::string> cases[] = {
      {"prepare " + model, "--output"},
      {"prepare " + model + " -o " + never + " --rays abc", "--rays"},
      {"prepare " + model + " -o " + never + " --rays 3", "--rays"},
      {"prepare " + model + " -o " + never + " --up-axis w", "--up-axis"},
      {"synth house -o " + never, "house"},
      {"synth lab -o " + never + " --seed x", "--seed"},
      {"simulate --model " + model + " --room 1 -o " + never, "--pack"},
      {"simulate --model " + model + " --pack " + pack + " -o " + never, "--room"},
      {"simulate --model " + model + " --pack " + pack + " --room 1 --pose 1,2,3,4 -o " + never,
       "--pose"},
      {"simulate --model " + model + " --pack " + pack + " --pose 1,2 -o " + never, "--pose"},
      {"register --pack " + pack, "--session"},
      {"register --pack " + pack + " --session " + never + " --threads many", "--threads"},
      {"review --pack " + pack + " --session " + never, "--model"},
      {"bench registration --model " + model, "--pack"},
      {"bench registration --pack " + pack + " --model " + model + " --peers nope", "--peers"},
      {"session replay " + never, "--pack"},
      {"session markers " + never, "--pack"},
      {"session info", "DIR"},
      {"export " + pack, "--ply"},
      {"markers remove " + pack, "--id"},
      {"markers add " + pack + " --element E --at 1,2 --id X", "--at"},
      {"markers sheet " + pack, "--output"},
      {"device add hl2 --user u", "--url"},
      {"push " + pack, "--device"},
      {"pull SESSION -o " + never, "--device"},
      {"sessions", "--device"},
      {"record", "--device"},
  };
  for (const auto& [args, option] : cases) {
    const Result r = runPlumb(args, *siteDir);
    EXPECT_EQ(r.status, 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(option), std::string::npos) << args << "\n" << r.err;
    const std::string command = args.substr(0, args.find(' '));
    EXPECT_NE(r.err.find("Usage: plumb " + command), std::string::npos) << args << "\n" << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(never));
  // Failures while running: a missing input file.
  const Result missing = runPlumb("inspect " + siteDir->file("no-such.plumbpack"), *siteDir);
  EXPECT_EQ(missing.status, 2) << missing.err;
  EXPECT_NE(missing.err.find("no-such.plumbpack"), std::string::npos) << missing.err;
  const Result noModel =
      runPlumb("prepare " + siteDir->file("no-such.glb") + " -o " + never, *siteDir);
  EXPECT_EQ(noModel.status, 2) << noModel.err;
  // A random as-built site is drawn for a room: a standing point alone is refused, saying so.
  const Result noRoom = runPlumb("simulate --model " + model + " --pack " + pack +
                                     " --pose 1,2,0,0 --random-as-built -o " + never + " -q",
                                 *siteDir);
  EXPECT_EQ(noRoom.status, 2) << noRoom.err;
  EXPECT_NE(noRoom.err.find("--room"), std::string::npos) << noRoom.err;
}

// Every command's help, and the list of commands, come from the option tables.
TEST_F(Cli, HelpListsEveryCommandAndItsOptions) {
  const Result list = runPlumb("--help", *siteDir);
  ASSERT_EQ(list.status, 0);
  for (const char* command : {"synth",
                              "prepare",
                              "inspect",
                              "export",
                              "simulate",
                              "register",
                              "review",
                              "session info",
                              "session replay",
                              "session markers",
                              "bench registration",
                              "device add",
                              "device list",
                              "device remove",
                              "push",
                              "sessions",
                              "pull",
                              "record",
                              "markers add",
                              "markers sheet",
                              "demo"}) {
    EXPECT_NE(list.out.find(std::string("  ") + command), std::string::npos) << command;
    const Result help = runPlumb(std::string(command) + " --help", *siteDir);
    EXPECT_EQ(help.status, 0) << command;
    EXPECT_NE(help.out.find(std::string("Usage: plumb ") + command), std::string::npos) << help.out;
  }
  const Result prepare = runPlumb("prepare --help", *siteDir);
  EXPECT_NE(prepare.out.find("Usage: plumb prepare MODEL -o PACK"), std::string::npos)
      << prepare.out;
  for (const char* option : {"--rays", "--up-axis", "--json", "--quiet", "--export-probes"})
    EXPECT_NE(prepare.out.find(option), std::string::npos) << option;
  const Result replay = runPlumb("session replay --help", *siteDir);
  for (const char* option : {"--pack", "--step", "--coarse-iterations", "--edge-tau"})
    EXPECT_NE(replay.out.find(option), std::string::npos) << option;
  const Result session = runPlumb("session", *siteDir);
  EXPECT_EQ(session.status, 1);
  EXPECT_NE(session.err.find("session replay DIR --pack PACK"), std::string::npos) << session.err;
}

TEST_F(Cli, SimulateThenRegisterReportsEveryField) {
  const std::string session = siteDir->file("session");
  const Result sim = runPlumb("simulate --model " + siteDir->file("site/model.glb") + " --pack " +
                                  siteDir->file("site.plumbpack") + " --room 1 --seed 4 -o " +
                                  session + " -q --json",
                              *siteDir);
  ASSERT_EQ(sim.status, 0) << sim.err;
  EXPECT_EQ(json(sim.out).value("frames").toInt(), 60);
  const Result reg = runPlumb("register --pack " + siteDir->file("site.plumbpack") + " --session " +
                                  session + " --json -q --threads 1",
                              *siteDir);
  ASSERT_EQ(reg.status, 0) << reg.err;
  const QJsonObject r = json(reg.out);
  for (const char* key : {"status", "workspace", "T_bim_from_world", "fitness", "inlierRmse",
                          "margin", "runnerUp", "secondsPerStage", "candidates", "errorToTruth"})
    EXPECT_TRUE(r.contains(key)) << key;
  EXPECT_EQ(r.value("T_bim_from_world").toArray().size(), 16);
  EXPECT_GT(r.value("peakRssMb").toDouble(), 1.0);  // this process's own peak, reported
  const QJsonObject work = r.value("workPerStage").toObject();
  EXPECT_GT(work.value("fuse").toObject().value("fusedPixels").toDouble(), 60 * 1000);
  EXPECT_GT(work.value("icp").toObject().value("neighbourQueries").toDouble(), 1000);
  const QString status = r.value("status").toString();
  EXPECT_TRUE(status == "registered" || status == "ambiguous" || status == "failed");
  if (status == "registered") {
    EXPECT_EQ(r.value("workspace").toInt(), 1);
    EXPECT_LT(r.value("errorToTruth").toObject().value("translationM").toDouble(), 0.05);
  }
}

// A session folder holding the headset's own mesh of the room instead of depth frames (as a
// device exports its spatial mapping): simulated as one, registered from it.
TEST_F(Cli, RegistersASessionThatHoldsTheHeadsetsMeshOfTheRoom) {
  const std::string session = siteDir->file("session-mesh");
  const Result sim = runPlumb("simulate --model " + siteDir->file("site/model.glb") + " --pack " +
                                  siteDir->file("site.plumbpack") +
                                  " --room 1 --seed 4 --as-mesh -o " + session + " -q --json",
                              *siteDir);
  ASSERT_EQ(sim.status, 0) << sim.err;
  EXPECT_EQ(json(sim.out).value("capture").toString(), "mesh");
  EXPECT_TRUE(std::filesystem::exists(session + "/mesh.ply"));
  EXPECT_TRUE(std::filesystem::exists(session + "/mesh_path.txt"));
  EXPECT_FALSE(std::filesystem::exists(session + "/Depth Long Throw.tar"));
  const Result reg = runPlumb(
      "register --pack " + siteDir->file("site.plumbpack") + " --session " + session + " --json -q",
      *siteDir);
  ASSERT_EQ(reg.status, 0) << reg.err;
  const QJsonObject r = json(reg.out);
  EXPECT_EQ(r.value("capture").toString(), "mesh");
  EXPECT_EQ(r.value("status").toString(), "registered")
      << r.value("reason").toString().toStdString();
  EXPECT_EQ(r.value("workspace").toInt(), 1);
  EXPECT_LT(r.value("errorToTruth").toObject().value("translationM").toDouble(), 0.03);
  // A mesh that cannot be read is refused by its name.
  std::ofstream(session + "/mesh.ply", std::ios::trunc) << "ply\nformat ascii 1.0\n";
  const Result bad = runPlumb(
      "register --pack " + siteDir->file("site.plumbpack") + " --session " + session + " -q",
      *siteDir);
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("mesh.ply"), std::string::npos) << bad.err;
}

// A pose the wearer is expected at (a file as truth.json and --json write): the search is local,
// the result says how far tracking was off, and a file that is not a pose is refused by name.
TEST_F(Cli, RegisterNearAnExpectedPose) {
  const std::string session = siteDir->file("session-expected");
  ASSERT_EQ(
      runPlumb("simulate --model " + siteDir->file("site/model.glb") + " --pack " +
                   siteDir->file("site.plumbpack") + " --room 1 --seed 4 -o " + session + " -q",
               *siteDir)
          .status,
      0);
  const std::string reg =
      "register --pack " + siteDir->file("site.plumbpack") + " --session " + session;
  const Result near =
      runPlumb(reg + " --expected-pose " + session + "/truth.json --json -q", *siteDir);
  ASSERT_EQ(near.status, 0) << near.err;
  const QJsonObject r = json(near.out);
  EXPECT_EQ(r.value("status").toString(), "registered")
      << r.value("reason").toString().toStdString();
  EXPECT_LT(r.value("errorToTruth").toObject().value("translationM").toDouble(), 0.02);
  EXPECT_LT(r.value("fromExpectedPose").toObject().value("movedM").toDouble(), 0.05);
  EXPECT_TRUE(r.value("secondsPerStage").toObject().contains("near prior"));
  const Result text = runPlumb(reg + " --expected-pose " + session + "/truth.json -q", *siteDir);
  EXPECT_NE(text.out.find("From the expected pose:"), std::string::npos) << text.out;

  const std::string notPose = siteDir->file("not-a-pose.json");
  std::ofstream(notPose) << "{\"T_bim_from_world\": [1, 2, 3]}";
  const Result bad = runPlumb(reg + " --expected-pose " + notPose + " -q", *siteDir);
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("not-a-pose.json"), std::string::npos) << bad.err;
}

TEST_F(Cli, MarkersArePlacedPrintedSeenOnReplayAndUsedByRegistration) {
  // A copy of the pack with markers (the other tests use the pack without).
  const std::string pack = siteDir->file("marked.plumbpack");
  std::filesystem::copy_file(siteDir->file("site.plumbpack"), pack,
                             std::filesystem::copy_options::overwrite_existing);
  const Result add = runPlumb("markers add " + pack + " --auto 4 --json", *siteDir);
  ASSERT_EQ(add.status, 0) << add.err;
  const QJsonArray markers = json(add.out).value("markers").toArray();
  ASSERT_GE(markers.size(), 2);
  const Result sheet =
      runPlumb("markers sheet " + pack + " -o " + siteDir->file("markers.pdf"), *siteDir);
  ASSERT_EQ(sheet.status, 0) << sheet.err;
  EXPECT_GT(std::filesystem::file_size(siteDir->file("markers.pdf")), 1000u);
  // Refused clearly: a code too small, an unknown element, a pack that is not one.
  const Result small = runPlumb("markers add " + pack + " --element " +
                                    markers[0]
                                        .toObject()
                                        .value("element")
                                        .toObject()
                                        .value("globalId")
                                        .toString()
                                        .toStdString() +
                                    " --at 0,0,0 --id X --size 0.03",
                                *siteDir);
  EXPECT_EQ(small.status, 2);
  EXPECT_NE(small.err.find("5 cm"), std::string::npos) << small.err;
  const Result unknown =
      runPlumb("markers add " + pack + " --element NOPE --at 0,0,0 --id X", *siteDir);
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.err.find("NOPE"), std::string::npos) << unknown.err;

  // A session 1.3 m in front of the first marker, looking at it first: the simulator prints the
  // pack's markers on the as-built walls, and the PV camera sees them during the sweep.
  const QJsonObject first = markers[0].toObject();
  const QJsonArray centre = first.value("centre").toArray(),
                   facing = first.value("facing").toArray();
  const double x = centre[0].toDouble() + 1.3 * facing[0].toDouble();
  const double y = centre[1].toDouble() + 1.3 * facing[1].toDouble();
  const double floor = centre[2].toDouble() - 1.5;  // placed 1.5 m above the floor
  const double heading = std::atan2(-facing[1].toDouble(), -facing[0].toDouble()) * 180 / M_PI;
  const std::string session = siteDir->file("marked-session");
  const Result sim = runPlumb("simulate --model " + siteDir->file("site/model.glb") + " --pack " +
                                  pack + " --pose " + std::to_string(x) + "," + std::to_string(y) +
                                  "," + std::to_string(floor) + "," + std::to_string(heading) +
                                  " --seed 6 -o " + session + " -q --json",
                              *siteDir);
  ASSERT_EQ(sim.status, 0) << sim.err;
  const int pvFrames = json(sim.out).value("pvFrames").toInt();
  std::printf("%d PV frames with a marker in view\n", pvFrames);
  ASSERT_GT(pvFrames, 0);
  const Result seen =
      runPlumb("session markers " + session + " --pack " + pack + " --json -q", *siteDir);
  ASSERT_EQ(seen.status, 0) << seen.err;
  const QJsonObject replay = json(seen.out);
  EXPECT_GT(replay.value("detections").toArray().size(), 0);
  ASSERT_TRUE(replay.value("found").toBool()) << seen.out;
  // Replay's detection agrees with what the device's QR API reported.
  EXPECT_LT(replay.value("toDevice").toObject().value("translationM").toDouble(), 0.05);

  const Result reg =
      runPlumb("register --pack " + pack + " --session " + session + " --json -q", *siteDir);
  ASSERT_EQ(reg.status, 0) << reg.err;
  const QJsonObject r = json(reg.out);
  EXPECT_EQ(r.value("method").toString(), QStringLiteral("hybrid")) << reg.out;
  EXPECT_EQ(r.value("status").toString(), QStringLiteral("registered"));
  EXPECT_LT(r.value("errorToTruth").toObject().value("translationM").toDouble(), 0.05) << reg.out;
  EXPECT_LT(r.value("errorToTruth").toObject().value("rotationDeg").toDouble(), 0.5) << reg.out;
}

TEST_F(Cli, RegistrationBenchReportsEveryFigureAsJsonAndCsv) {
  const std::string site = " --pack " + siteDir->file("site.plumbpack") + " --model " +
                           siteDir->file("site/model.glb") + " --trials 2 --seed 3 -q";
  const std::string csv = siteDir->file("bench.csv");
  const Result run = runPlumb("bench registration" + site + " --memory-trials 1 --json --work " +
                                  siteDir->file("bench-work") + " --csv " + csv,
                              *siteDir);
  ASSERT_EQ(run.status, 0) << run.err;
  const QJsonObject plumbMethod =
      json(run.out).value("methods").toObject().value("plumb").toObject();
  for (const char* key : {"success_rate", "false_confident_rate", "median_ms", "p95_ms",
                          "median_t_err_m", "median_r_err_deg", "peak_rss_mb"})
    EXPECT_TRUE(plumbMethod.contains(key)) << key;
  EXPECT_EQ(plumbMethod.value("trials").toInt(), 2);
  // The work each stage does, counted by the engine, and this machine's time per operation.
  const QJsonObject work = plumbMethod.value("median_stage_work").toObject();
  EXPECT_GT(work.value("features").toObject().value("describedPoints").toDouble(), 100);
  EXPECT_GT(work.value("coarse").toObject().value("hypotheses").toDouble(), 100);
  EXPECT_GT(work.value("icp").toObject().value("neighbourQueries").toDouble(), 1000);
  EXPECT_GT(plumbMethod.value("stage_ns_per_operation").toObject().value("icp").toDouble(), 0);
  // The engine's memory comes from a `plumb register` process of its own.
  EXPECT_GT(plumbMethod.value("peak_rss_mb").toDouble(), 1.0);
  std::ifstream summary(csv), trials(csv + ".trials.csv");
  std::string header, row;
  ASSERT_TRUE(std::getline(summary, header));
  EXPECT_EQ(header.rfind("method,trials,success_rate,", 0), 0u) << header;
  ASSERT_TRUE(std::getline(summary, row));
  EXPECT_EQ(row.rfind("plumb,2,", 0), 0u) << row;
  int trialRows = 0;
  for (std::string line; std::getline(trials, line);) trialRows += line.rfind("plumb,", 0) == 0;
  EXPECT_EQ(trialRows, 2);

  // Near an expected pose: within its reach, and 2 to 4 radii off (to be refused).
  const Result expected =
      runPlumb("bench registration" + site + " --expected-pose-trials --json", *siteDir);
  ASSERT_EQ(expected.status, 0) << expected.err;
  const QJsonObject methods = json(expected.out).value("methods").toObject();
  for (const char* name : {"plumb", "expected", "expected-off"})
    EXPECT_EQ(methods.value(name).toObject().value("trials").toInt(), 2) << name;
  EXPECT_EQ(methods.value("expected-off").toObject().value("false_confident_rate").toDouble(), 0.0);

  // The whole-building ablation stands in for Plumb's stages.
  const Result whole = runPlumb("bench registration" + site + " --whole-building --json", *siteDir);
  ASSERT_EQ(whole.status, 0) << whole.err;
  EXPECT_EQ(json(whole.out)
                .value("methods")
                .toObject()
                .value("whole-building")
                .toObject()
                .value("trials")
                .toInt(),
            2);
}

TEST_F(Cli, ReviewWritesTheElementTable) {
  const std::string session = siteDir->file("review-session");
  ASSERT_EQ(
      runPlumb("simulate --model " + siteDir->file("site/model.glb") + " --pack " +
                   siteDir->file("site.plumbpack") + " --room 1 --seed 4 -o " + session + " -q",
               *siteDir)
          .status,
      0);
  // As the headset app would, the attempt is recorded in the session's log first.
  const Result recorded = runPlumb("register --pack " + siteDir->file("site.plumbpack") +
                                       " --session " + session + " --record -q",
                                   *siteDir);
  ASSERT_EQ(recorded.status, 0) << recorded.err;
  const std::string csv = siteDir->file("elements.csv");
  const Result run =
      runPlumb("review --model " + siteDir->file("site/model.glb") + " --pack " +
                   siteDir->file("site.plumbpack") + " --session " + session + " --csv " + csv +
                   " --ply " + siteDir->file("deviation.ply") + " --json -q",
               *siteDir);
  if (run.status == 2) {  // the sweep did not register: the review says so and writes nothing
    EXPECT_NE(run.err.find("did not register"), std::string::npos) << run.err;
    EXPECT_FALSE(std::filesystem::exists(csv));
    return;
  }
  ASSERT_EQ(run.status, 0) << run.err;
  const QJsonObject summary = json(run.out);
  // The as-built is the model itself: nothing is out of tolerance or missing. What the sweep
  // cannot confirm (a wall that alone fixes the pose along its normal) is uncertain, and says
  // why.
  EXPECT_GT(summary.value("byStatus").toObject().value("within").toInt(), 0);
  for (const auto& v : summary.value("flagged").toArray()) {
    const QJsonObject e = v.toObject();
    EXPECT_EQ(e.value("status").toString(), "uncertain")
        << e.value("name").toString().toStdString();
    EXPECT_TRUE(e.value("absorbedShare").toDouble() > 0.65 ||
                std::fabs(e.value("positionDeviationM").toDouble() -
                          e.value("toleranceM").toDouble()) <= e.value("uncertaintyM").toDouble())
        << e.value("name").toString().toStdString();
  }
  // The desktop's registration confirms the recorded one.
  const QJsonObject log = summary.value("recorded").toObject();
  EXPECT_EQ(log.value("records").toInt(), 2);  // the session's start, then the registration
  EXPECT_TRUE(log.value("agrees").toBool());
  EXPECT_LT(log.value("translationM").toDouble(), 0.02);
  std::ifstream in(csv);
  std::string header;
  ASSERT_TRUE(std::getline(in, header));
  EXPECT_EQ(header.rfind("GlobalId,type,name,storey,", 0), 0u) << header;
  EXPECT_NE(header.find("median_signed_m"), std::string::npos);
  EXPECT_NE(header.find(",status"), std::string::npos);
  // The deviation points: a PLY whose float property `deviation` CloudCompare reads back.
  const std::string ply = slurp(siteDir->file("deviation.ply"));
  EXPECT_NE(ply.find("property float deviation\n"), std::string::npos);
  if (std::filesystem::exists("/usr/bin/CloudCompare")) {
    const std::string command = "cd '" + siteDir->path().string() +
                                "' && QT_QPA_PLATFORM=offscreen /usr/bin/CloudCompare -SILENT "
                                "-AUTO_SAVE OFF -C_EXPORT_FMT ASC -O deviation.ply -SAVE_CLOUDS "
                                "FILE deviation.asc > cc.log 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0);
    std::ifstream asc(siteDir->file("deviation.asc"));
    std::size_t rows = 0, withinBand = 0;
    for (std::string line; std::getline(asc, line); ++rows) {
      std::istringstream fields(line);
      double x, y, z, d;
      if (fields >> x >> y >> z >> d && std::fabs(d) <= 0.15) ++withinBand;
    }
    EXPECT_GT(rows, 1000u);
    EXPECT_EQ(withinBand, rows);  // every row has its deviation, within the review band
  }
}

TEST_F(Cli, ReviewReportsFindingsAsPdfBcfAndCsv) {
  const std::string model = siteDir->file("site/model.glb"), pack = siteDir->file("site.plumbpack");
  const std::string clean = siteDir->file("findings-clean");
  ASSERT_EQ(runPlumb("simulate --model " + model + " --pack " + pack + " --room 1 --seed 1 -o " +
                         clean + " -q",
                     *siteDir)
                .status,
            0);
  const Result asDesigned =
      runPlumb("review --pack " + pack + " --model " + model + " --session " + clean + " --json -q",
               *siteDir);
  if (asDesigned.status == 2) GTEST_SKIP() << "the sweep did not register: " << asDesigned.err;
  ASSERT_EQ(asDesigned.status, 0) << asDesigned.err;
  // The best-seen element that is neither wall nor slab (registration leans on those) is moved
  // 10 cm, and a pallet put in the room.
  QString removed;
  double most = 0;
  for (const auto& v : json(asDesigned.out).value("elements").toArray()) {
    const QJsonObject e = v.toObject();
    const QString type = e.value("type").toString();
    if (type.startsWith("IfcWall") || type == "IfcSlab" || e.value("status").toString() != "within")
      continue;
    if (e.value("points").toDouble() > most) {
      most = e.value("points").toDouble();
      removed = e.value("globalId").toString();
    }
  }
  ASSERT_FALSE(removed.isEmpty());
  const std::string spec = siteDir->file("findings-spec.json");
  std::ofstream(spec) << R"({"move": [{"globalId": ")" << removed.toStdString()
                      << R"(", "offsetM": [0.1, 0.05, 0]}], "clutter": [{"kind": )"
                         R"("pallet", "count": 1}], "seed": 5})";
  const std::string session = siteDir->file("findings-session");
  ASSERT_EQ(runPlumb("simulate --model " + model + " --pack " + pack +
                         " --room 1 --seed 1 --deviations " + spec + " -o " + session + " -q",
                     *siteDir)
                .status,
            0);
  const std::string pdf = siteDir->file("review.pdf"), bcf = siteDir->file("review.bcf"),
                    bcf3 = siteDir->file("review3.bcf"), csv = siteDir->file("review.csv");
  // The coordinator knows the room: the review searches it only. A name the pack does not list
  // is refused with the names it does.
  const Result unknown = runPlumb("review --pack " + pack + " --model " + model + " --session " +
                                      session + " --workspace no-such-room -q",
                                  *siteDir);
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.err.find("has no workspace 'no-such-room'"), std::string::npos) << unknown.err;
  EXPECT_NE(unknown.err.find(pack), std::string::npos) << unknown.err;
  const Result run = runPlumb("review --pack " + pack + " --model " + model + " --session " +
                                  session + " --workspace 1 --tolerance din18202-finished --pdf " +
                                  pdf + " --bcf " + bcf + " --bcf3 " + bcf3 + " --csv " + csv +
                                  " --author coordinator@example.com --json -q",
                              *siteDir);
  ASSERT_EQ(run.status, 0) << run.err;
  const QJsonObject summary = json(run.out);
  const QJsonArray searched =
      summary.value("registration").toObject().value("searchedWorkspaces").toArray();
  ASSERT_EQ(searched.size(), 1);
  EXPECT_EQ(summary.value("registration").toObject().value("workspace").toInt(), 1);
  EXPECT_EQ(summary.value("tolerancePreset").toString(), "din18202-finished");
  bool found = false;
  for (const auto& v : summary.value("flagged").toArray())
    found = found || (v.toObject().value("globalId").toString() == removed &&
                      v.toObject().value("status").toString() == "out of tolerance" &&
                      v.toObject().value("positionDeviationM").toDouble() > 0.05);
  EXPECT_TRUE(found) << "the moved element is not reported out of tolerance";
  const int unexpected = summary.value("unexpected").toArray().size();
  // Every element's figures are in the JSON, in view or not.
  for (const auto& v : summary.value("elements").toArray())
    for (const char* key : {"globalId", "status", "positionDeviationM", "observedShare",
                            "toleranceM", "uncertaintyM", "p95AbsM"})
      EXPECT_TRUE(v.toObject().contains(key)) << key;

  // BCF: one topic per finding, Procore's profile met, each linked to an element.
  const plumb::BcfArchive archive = plumb::readBcf(bcf);
  int findings = 0;
  for (const auto& v : summary.value("flagged").toArray())
    findings += v.toObject().value("status").toString() != "uncertain" ? 1 : 0;
  EXPECT_EQ(int(archive.topics.size()), findings + unexpected);
  const std::vector<std::string> problems = plumb::procoreProblems(archive);
  EXPECT_TRUE(problems.empty()) << problems.front();
  bool topicForRemoved = false;
  for (const plumb::BcfTopic& t : archive.topics) {
    EXPECT_EQ(t.author, "coordinator@example.com");
    ASSERT_TRUE(t.camera.has_value());
    EXPECT_GE(t.camera->fieldOfViewDeg, 45);
    EXPECT_LE(t.camera->fieldOfViewDeg, 60);
    EXPECT_EQ(t.snapshotPng.substr(1, 3), "PNG");
    topicForRemoved =
        topicForRemoved || t.ifcGuids == std::vector<std::string>{removed.toStdString()};
  }
  EXPECT_TRUE(topicForRemoved);
  EXPECT_EQ(plumb::readBcf(bcf3).versionId, "3.0");
  const std::string schemas = plumb::test::sharedData("bcf");
  if (!schemas.empty() && std::filesystem::exists(schemas) &&
      std::system("command -v xmllint > /dev/null 2>&1") == 0) {
    for (const auto& [file, folder] : {std::pair{bcf, "2.1"}, std::pair{bcf3, "3.0"}}) {
      const std::string out = siteDir->file(std::string("unzipped-") + folder);
      ASSERT_EQ(
          std::system(
              ("mkdir -p '" + out + "' && cd '" + out + "' && unzip -q -o '" + file + "'").c_str()),
          0);
      const std::string xsd = schemas + "/" + folder;
      for (const auto& entry : std::filesystem::recursive_directory_iterator(out)) {
        const std::string ext = entry.path().extension().string();
        const std::string name = entry.path().filename().string();
        std::string schema = ext == ".bcf"              ? "markup.xsd"
                             : ext == ".bcfv"           ? "visinfo.xsd"
                             : ext == ".bcfp"           ? "project.xsd"
                             : name == "bcf.version"    ? "version.xsd"
                             : name == "extensions.xml" ? "extensions.xsd"
                                                        : "";
        if (schema.empty()) continue;
        const std::string command = "xmllint --noout --schema '" + xsd + "/" + schema + "' '" +
                                    entry.path().string() + "' > /dev/null 2>&1";
        EXPECT_EQ(std::system(command.c_str()), 0)
            << entry.path() << " against " << folder << "/" << schema;
      }
    }
  }

  // PDF: rendered to PNG by poppler, and its text names the finding.
  ASSERT_TRUE(std::filesystem::exists(pdf));
  if (std::system("command -v pdftoppm > /dev/null 2>&1") == 0) {
    ASSERT_EQ(
        std::system(("pdftoppm -r 40 -png -f 1 -l 2 '" + pdf + "' '" + siteDir->file("page") + "'")
                        .c_str()),
        0);
    EXPECT_TRUE(std::filesystem::exists(siteDir->file("page-1.png")));
    ASSERT_EQ(
        std::system(("pdftotext '" + pdf + "' '" + siteDir->file("review.txt") + "'").c_str()), 0);
    const std::string text = slurp(siteDir->file("review.txt"));
    EXPECT_NE(text.find("Plumb deviation review"), std::string::npos);
    EXPECT_NE(text.find("Summary by status"), std::string::npos);
    EXPECT_NE(text.find("Deviation histogram"), std::string::npos);
    EXPECT_NE(text.find(removed.toStdString()), std::string::npos);
    EXPECT_NE(text.find("simulated by plumb simulate"), std::string::npos);  // the device
  }
  std::ifstream table(csv);
  std::string header;
  ASSERT_TRUE(std::getline(table, header));
  for (const char* column : {"GlobalId,type,name,storey,", "observed_share", "flatness_gap_m",
                             "position_deviation_m", "uncertainty_m", ",status"})
    EXPECT_NE(header.find(column), std::string::npos) << column;

  // A tolerance preset that does not exist is refused before anything is written.
  const Result bad =
      runPlumb("review --pack " + pack + " --model " + model + " --session " + session +
                   " --tolerance din0000 --pdf " + siteDir->file("never.pdf") + " -q",
               *siteDir);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("din0000"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(siteDir->file("never.pdf")));

  // A pose given by hand: the simulator's own truth.json is such a file. The review uses it
  // (method "manual") and finds the moved element again; a file that is no rigid pose is
  // refused, naming it.
  const Result byHand = runPlumb("review --pack " + pack + " --model " + model + " --session " +
                                     session + " --pose-file " + session + "/truth.json --json -q",
                                 *siteDir);
  ASSERT_EQ(byHand.status, 0) << byHand.err;
  const QJsonObject handSummary = json(byHand.out);
  const QJsonObject handRegistration = handSummary.value("registration").toObject();
  EXPECT_EQ(handRegistration.value("method").toString(), "manual");
  EXPECT_LT(handRegistration.value("errorToTruth").toObject().value("translationM").toDouble(1),
            1e-9);
  bool movedFound = false;
  for (const auto& v : handSummary.value("flagged").toArray())
    movedFound = movedFound || v.toObject().value("globalId").toString() == removed;
  EXPECT_TRUE(movedFound);
  const std::string scaled = siteDir->file("scaled-pose.json");
  std::ofstream(scaled) << R"({"T_bim_from_world": [2,0,0,0, 0,2,0,0, 0,0,2,0, 0,0,0,1]})";
  const Result notRigid = runPlumb("review --pack " + pack + " --model " + model + " --session " +
                                       session + " --pose-file " + scaled + " -q",
                                   *siteDir);
  EXPECT_EQ(notRigid.status, 2);
  EXPECT_NE(notRigid.err.find(scaled), std::string::npos) << notRigid.err;
  EXPECT_NE(notRigid.err.find("not a rotation"), std::string::npos) << notRigid.err;
}

TEST_F(Cli, ReplayConfirmsTheRecordedRegistrationOrReportsTheDisagreement) {
  const std::string session = siteDir->file("replay-session"),
                    pack = siteDir->file("site.plumbpack");
  ASSERT_EQ(runPlumb("simulate --model " + siteDir->file("site/model.glb") + " --pack " + pack +
                         " --room 1 --seed 1 -o " + session + " -q",
                     *siteDir)
                .status,
            0);
  const Result recorded = runPlumb(
      "register --pack " + pack + " --session " + session + " --record --json -q", *siteDir);
  ASSERT_EQ(recorded.status, 0) << recorded.err;
  if (json(recorded.out).value("status").toString() != "registered")
    GTEST_SKIP() << "the sweep did not register";
  // Frame by frame, from the start: the last step is the recorded pose, found again.
  const Result replay =
      runPlumb("session replay " + session + " --pack " + pack + " --step 20 --json -q", *siteDir);
  ASSERT_EQ(replay.status, 0) << replay.err;
  QJsonObject r = json(replay.out);
  const QJsonArray steps = r.value("steps").toArray();
  ASSERT_EQ(steps.size(), 3);  // frames 19, 39, 59
  EXPECT_EQ(steps[2].toObject().value("frame").toInt(), 59);
  EXPECT_TRUE(r.value("agrees").toBool());
  EXPECT_LT(
      r.value("final").toObject().value("toRecorded").toObject().value("translationM").toDouble(),
      0.01);
  EXPECT_LT(
      r.value("final").toObject().value("toTruth").toObject().value("translationM").toDouble(),
      0.03);
  // From a later start and another seed: still the same pose.
  const Result later = runPlumb("session replay " + session + " --pack " + pack +
                                    " --first-frame 30 --step 30 --seed 9 --json -q",
                                *siteDir);
  ASSERT_EQ(later.status, 0) << later.err;
  r = json(later.out);
  EXPECT_EQ(r.value("firstFrame").toInt(), 30);
  EXPECT_EQ(r.value("steps").toArray().size(), 1);
  // A headset that recorded a pose 10 cm off: the replay says so.
  Eigen::Matrix4d wrong = Eigen::Matrix4d::Identity();
  const QJsonArray pose = json(recorded.out).value("T_bim_from_world").toArray();
  for (int k = 0; k < 16; ++k) wrong(k / 4, k % 4) = pose[k].toDouble();
  wrong(0, 3) += 0.10;
  {
    plumb::SessionLogWriter log(session + "/plumb-session.log");
    nlohmann::json record = {
        {"type", "registration"}, {"method", "geometry"}, {"status", "registered"}};
    for (int k = 0; k < 16; ++k) record["T_bim_from_world"].push_back(wrong(k / 4, k % 4));
    log.append(record);
  }
  const Result disagree =
      runPlumb("session replay " + session + " --pack " + pack + " --step 60 -q", *siteDir);
  ASSERT_EQ(disagree.status, 0) << disagree.err;
  EXPECT_NE(disagree.out.find("DISAGREEMENT"), std::string::npos) << disagree.out;
  EXPECT_NE(disagree.out.find("10.0"), std::string::npos) << disagree.out;  // cm off
  // A frame range outside the recording is refused.
  const Result outside =
      runPlumb("session replay " + session + " --pack " + pack + " --first-frame 70 -q", *siteDir);
  EXPECT_EQ(outside.status, 2);
  EXPECT_NE(outside.err.find("60 frames"), std::string::npos) << outside.err;
}

TEST_F(Cli, SessionInfoTellsWhatWasRecovered) {
  const std::string session = siteDir->file("session-info");
  ASSERT_EQ(
      runPlumb("simulate --model " + siteDir->file("site/model.glb") + " --pack " +
                   siteDir->file("site.plumbpack") + " --room 1 --seed 2 -o " + session + " -q",
               *siteDir)
          .status,
      0);
  ASSERT_EQ(runPlumb("register --pack " + siteDir->file("site.plumbpack") + " --session " +
                         session + " --record -q",
                     *siteDir)
                .status,
            0);
  const Result whole = runPlumb("session info " + session + " --json -q", *siteDir);
  ASSERT_EQ(whole.status, 0) << whole.err;
  QJsonObject info = json(whole.out);
  EXPECT_EQ(info.value("frames").toInt(), 60);
  EXPECT_NEAR(info.value("durationS").toDouble(), 11.8, 0.01);  // 60 frames at 5 Hz
  // The simulated headset's session record, then the registration.
  EXPECT_EQ(info.value("log").toObject().value("records").toInt(), 2);
  EXPECT_EQ(info.value("log").toObject().value("byType").toObject().value("session").toInt(), 1);
  EXPECT_TRUE(info.value("complete").toBool());
  // Options may come before the action.
  const Result optionsFirst = runPlumb("session --json -q info " + session, *siteDir);
  ASSERT_EQ(optionsFirst.status, 0) << optionsFirst.err;
  EXPECT_EQ(json(optionsFirst.out).value("frames").toInt(), 60);
  // The headset died: the archive cut at 70 %, the log inside its record.
  const std::string tar = session + "/Depth Long Throw.tar", log = session + "/plumb-session.log";
  const std::string tarBytes = slurp(tar), logBytes = slurp(log);
  std::ofstream(tar, std::ios::binary | std::ios::trunc)
      << tarBytes.substr(0, tarBytes.size() * 7 / 10);
  std::ofstream(log, std::ios::binary | std::ios::trunc) << logBytes.substr(0, logBytes.size() - 5);
  const Result cut = runPlumb("session info " + session + " --json -q", *siteDir);
  ASSERT_EQ(cut.status, 0) << cut.err;
  info = json(cut.out);
  EXPECT_FALSE(info.value("complete").toBool());
  EXPECT_GT(info.value("frames").toInt(), 35);
  EXPECT_LT(info.value("frames").toInt(), 45);
  EXPECT_EQ(info.value("log").toObject().value("records").toInt(), 1);  // the registration lost
  EXPECT_EQ(info.value("warnings").toArray().size(), 2);
}

TEST_F(Cli, CutRecordingKeepsItsCompleteFramesAndSaysSo) {
  const std::string session = siteDir->file("session-cut");
  ASSERT_EQ(runPlumb("simulate --model " + siteDir->file("site/model.glb") + " --pack " +
                         siteDir->file("site.plumbpack") + " --room 0 -o " + session + " -q",
                     *siteDir)
                .status,
            0);
  const std::string tar = session + "/Depth Long Throw.tar";
  const std::string bytes = slurp(tar);
  // A headset that died a third of the way through: the frames before the cut are used, and
  // the loss is reported with the file's name.
  std::ofstream(tar, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 3);
  const Result r = runPlumb(
      "register --pack " + siteDir->file("site.plumbpack") + " --session " + session + " -q --json",
      *siteDir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("Depth Long Throw.tar is cut short"), std::string::npos) << r.err;
  const QJsonObject summary = json(r.out);
  EXPECT_EQ(summary.value("recordingWarnings").toArray().size(), 1);
  EXPECT_LT(summary.value("scan").toObject().value("frames").toInt(), 60);
  EXPECT_GT(summary.value("scan").toObject().value("frames").toInt(), 10);
  // Cut before its first complete frame there is nothing to use: a clear error naming the file.
  std::ofstream(tar, std::ios::binary | std::ios::trunc) << bytes.substr(0, 1000);
  const Result none = runPlumb(
      "register --pack " + siteDir->file("site.plumbpack") + " --session " + session + " -q",
      *siteDir);
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("Depth Long Throw.tar"), std::string::npos) << none.err;
}

}  // namespace
