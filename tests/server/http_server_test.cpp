#include "hybridcat/server/http_server.h"

#include <gtest/gtest.h>
#include <httplib.h>

#include <atomic>
#include <filesystem>
#include <thread>

#include "hybridcat/vision/perception.h"

namespace hybridcat::server {
namespace {

using nlohmann::json;

// A server on the loopback address and a free port, run on its own thread for one test.
class HttpServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("hybridcat_http_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    if (server_) server_->stop();
    if (thread_.joinable()) thread_.join();
    server_.reset();
    api_.reset();
    std::filesystem::remove_all(dir_);
  }

  void start(ServerOptions options = {}) {
    auto session = session::Session::create((dir_ / "kb.sqlite").string(), session::NewStore{});
    api_ = SupervisorApi::create(std::move(session).value(), [] {
             return vision::Perception::withShippedModels();
           }).value();
    options.port = 0;
    server_ = HttpServer::bind(*api_, options).value();
    thread_ = std::thread([this] { (void)server_->run(); });
    client_ = std::make_unique<httplib::Client>("127.0.0.1", server_->port());
  }

  std::string decide() {
    auto res =
        client_->Post("/api/objects", R"({"values": [1, 0, 0, 0, 1, 0]})", "application/json");
    EXPECT_TRUE(res);
    EXPECT_EQ(res->status, 201);
    return json::parse(res->body)["id"];
  }

  std::int64_t episodes() {
    auto res = client_->Get("/api/state");
    return json::parse(res->body)["episodes"].get<std::int64_t>();
  }

  std::filesystem::path dir_;
  std::unique_ptr<SupervisorApi> api_;
  std::unique_ptr<HttpServer> server_;
  std::thread thread_;
  std::unique_ptr<httplib::Client> client_;
};

TEST_F(HttpServerTest, ThePageAndItsScriptsAreServed) {
  start();
  auto page = client_->Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("<script src=\"app.js\">"), std::string::npos);
  EXPECT_EQ(client_->Get("/app.js")->get_header_value("Content-Type"),
            "text/javascript; charset=utf-8");
  EXPECT_EQ(client_->Get("/style.css")->status, 200);
  EXPECT_EQ(server_->url(), "http://127.0.0.1:" + std::to_string(server_->port()) + "/");
}

TEST_F(HttpServerTest, AStepOverHttp) {
  start();
  const std::string id = decide();
  auto answered = client_->Post(("/api/objects/" + id + "/reward").c_str(), R"({"reward": "+"})",
                                "application/json");
  ASSERT_TRUE(answered);
  EXPECT_EQ(answered->status, 200) << answered->body;
  EXPECT_EQ(episodes(), 1);
  auto again = client_->Post(("/api/objects/" + id + "/reward").c_str(), R"({"reward": "+"})",
                             "application/json");
  EXPECT_EQ(again->status, 409);
  EXPECT_EQ(client_->Get("/api/history")->status, 200);
  EXPECT_EQ(client_->Get("/api/knowledge")->status, 200);
  auto graph = client_->Get("/api/graph.svg");
  EXPECT_EQ(graph->get_header_value("Content-Type"), "image/svg+xml");
  EXPECT_EQ(client_->Post("/api/undo")->status, 200);
  EXPECT_EQ(episodes(), 0);
}

TEST_F(HttpServerTest, BadRequestsGetAClearRefusalAndChangeNothing) {
  start();
  const std::string id = decide();
  auto malformed = client_->Post(("/api/objects/" + id + "/reward").c_str(),
                                 "{\"reward\": ", "application/json");
  EXPECT_EQ(malformed->status, 400);
  EXPECT_NE(json::parse(malformed->body)["error"].get<std::string>().find("not JSON"),
            std::string::npos);
  // A number beyond a double is refused like any other bad JSON, not a server error.
  auto overflow =
      client_->Post("/api/objects", R"({"values": [1e999, 0, 0, 0, 1, 0]})", "application/json");
  EXPECT_EQ(overflow->status, 400);
  EXPECT_NE(overflow->body.find("not JSON"), std::string::npos) << overflow->body;
  auto wrong_type = client_->Post("/api/objects", "hello", "text/plain");
  EXPECT_EQ(wrong_type->status, 415);
  for (const char* path : {"/../../etc/passwd", "/%2e%2e/%2e%2e/etc/passwd", "/api/../kb.sqlite",
                           "/api/objects/../../kb.sqlite/photo.png", "/kb.sqlite"}) {
    auto res = client_->Get(path);
    ASSERT_TRUE(res) << path;
    EXPECT_GE(res->status, 400) << path;
    EXPECT_LT(res->status, 500) << path;
    EXPECT_EQ(res->body.find("SQLite"), std::string::npos) << path;
  }
  EXPECT_EQ(episodes(), 0);
  auto state = json::parse(client_->Get("/api/state")->body);
  EXPECT_EQ(state["pending"]["id"], id);  // the refusals left the decision pending
}

TEST_F(HttpServerTest, AnUploadOverTheLimitIsRefused) {
  ServerOptions options;
  options.max_upload_bytes = 64 << 10;
  start(options);
  auto res = client_->Post("/api/objects", std::string(100 << 10, 'x'), "image/png");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 413);
  EXPECT_NE(res->body.find("larger than"), std::string::npos);
  EXPECT_EQ(episodes(), 0);
}

TEST_F(HttpServerTest, WithATokenEveryRequestMustCarryIt) {
  ServerOptions options;
  options.token = "s3cret";
  start(options);
  EXPECT_EQ(client_->Get("/")->status, 401);
  EXPECT_EQ(client_->Get("/api/state?token=wrong")->status, 401);
  EXPECT_EQ(client_->Post("/api/objects", R"({"values": [1, 0, 0, 0, 1, 0]})", "application/json")
                ->status,
            401);
  EXPECT_EQ(client_->Get("/api/state?token=s3cret")->status, 200);
  httplib::Headers bearer = {{"Authorization", "Bearer s3cret"}};
  EXPECT_EQ(client_->Get("/api/state", bearer)->status, 200);
  EXPECT_NE(server_->url().find("?token=s3cret"), std::string::npos);
  EXPECT_EQ(api_->state().body["episodes"], 0);
}

TEST(HttpServerBind, AnAddressBeyondTheLoopbackNeedsAToken) {
  EXPECT_TRUE(isLoopback("127.0.0.1"));
  EXPECT_TRUE(isLoopback("localhost"));
  EXPECT_TRUE(isLoopback("::1"));
  EXPECT_FALSE(isLoopback("0.0.0.0"));
  EXPECT_FALSE(isLoopback("192.168.1.5"));
  const auto dir = std::filesystem::temp_directory_path() / "hybridcat_http_bind";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  auto session = session::Session::create((dir / "kb.sqlite").string(), session::NewStore{});
  auto api = SupervisorApi::create(std::move(session).value(), [] {
               return vision::Perception::withShippedModels();
             }).value();
  ServerOptions options;
  options.host = "0.0.0.0";
  options.port = 0;
  auto refused = HttpServer::bind(*api, options);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("--token"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_F(HttpServerTest, PagesFollowChangesThroughServerSentEvents) {
  start();
  std::string received;  // the listener's until it is joined
  std::atomic<bool> connected = false;
  std::thread listener([&] {
    httplib::Client events("127.0.0.1", server_->port());
    events.set_read_timeout(10, 0);
    events.Get("/api/events", [&](const char* data, std::size_t length) {
      received.append(data, length);
      connected = true;
      return received.find("\"kind\":\"decision\"") == std::string::npos;
    });
  });
  // Until the listener is connected a decision would go unseen by it: retry a few times.
  for (int attempt = 0; attempt < 250 && !connected; ++attempt) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  decide();
  listener.join();
  EXPECT_NE(received.find("data: {"), std::string::npos) << received;
}

}  // namespace
}  // namespace hybridcat::server
