// imubench live's web server: cpp-httplib (Debian libcpp-httplib-dev) serving the page (web/live/), dygraphs and the
// JSON API the page uses (docs/live.md). Bound to 127.0.0.1 unless --listen says otherwise, and then every request needs
// the random token the printed URL carries.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include "app/outputs/report_html.h"  // dygraphsDir
#include "app/pipeline/simulate.h"    // imubenchHome
#include "app/util/lang.h"
#include "app/util/process.h"
#include "app/util/run_dir.h"
#include "app/verbs/live.h"
// Last: it brings <resolv.h>, whose _res macro would rewrite Eigen's parameter names.
#include <httplib.h>

namespace imubench {

namespace {

constexpr size_t kMaxBody = 16 * 1024;  // a request body beyond this is refused (400)
constexpr int kMaxWaiting = 16;         // event streams, and frames waited for, at once (each holds a thread)

std::string readWhole(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + msgText(": cannot read", " : lecture impossible"));
  std::ostringstream o;
  o << f.rdbuf();
  return o.str();
}

std::string randomToken() {
  std::random_device rd;
  std::string t;
  static const char* const kHex = "0123456789abcdef";
  for (int i = 0; i < 32; ++i) t += kHex[rd() % 16];
  return t;
}

std::string dump(const nlohmann::json& j) { return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); }

void replyJson(httplib::Response& res, const nlohmann::json& j, int status = 200) {
  res.status = status;
  res.set_header("Cache-Control", "no-store");
  res.set_content(dump(j), "application/json; charset=utf-8");
}

void replyError(httplib::Response& res, int status, const std::string& message) {
  replyJson(res, {{"error", message}}, status);
}

}  // namespace

int serveLive(LiveLab& lab, const LiveServerOptions& o) {
  const Lang L = messageLang();
  // The page's files, read once (a missing one is the installation's fault: said before anything listens).
  const std::string web = imubenchHome() + "/web/live";
  struct File {
    const char* path;
    std::string type, body;
  };
  std::vector<File> files = {{"/", "text/html; charset=utf-8", readWhole(web + "/index.html")},
                             {"/live.js", "text/javascript; charset=utf-8", readWhole(web + "/live.js")},
                             {"/live.css", "text/css; charset=utf-8", readWhole(web + "/live.css")},
                             {"/dygraph.min.js", "text/javascript; charset=utf-8",
                              readWhole(dygraphsDir() + "/dygraph.min.js")},
                             {"/dygraph.min.css", "text/css; charset=utf-8", readWhole(dygraphsDir() + "/dygraph.min.css")}};
  for (auto& f : files)  // no source-map fetch from the page
    if (const size_t at = f.body.find("//# sourceMappingURL"); at != std::string::npos) f.body.erase(at);

  if (o.listen.empty())
    throw ScenarioError(msgText("--listen: expected an address (127.0.0.1, the default, is this machine only)",
                                "--listen : une adresse est attendue (127.0.0.1, par défaut, est cette machine seule)"));
  const bool local = o.listen == "127.0.0.1" || o.listen == "localhost" || o.listen == "::1";
  std::atomic<int> streams{0}, waiting_frames{0};
  const std::string token = local ? "" : randomToken();
  httplib::Server svr;
  // SO_REUSEADDR alone: cpp-httplib's default adds SO_REUSEPORT, which would let a second lab (or any program of this
  // user) listen on the same port and take half of the page's connections.
  svr.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, reinterpret_cast<const void*>(&yes), sizeof(yes));
  });
  svr.set_payload_max_length(1024 * 1024);
  // Each open page holds a thread for its event stream and a record stop one for the re-run: room for a few pages.
  svr.new_task_queue = [] { return new httplib::ThreadPool(2 * kMaxWaiting + 32); };
  svr.set_keep_alive_timeout(2);  // an idle kept-alive connection holds a thread too
  // Each answer at once: cpp-httplib writes a response's header and body apart, and with Nagle's algorithm on, a kept-
  // alive connection then waits for the client's delayed ACK (40 ms a frame or a POST).
  svr.set_tcp_nodelay(true);
  svr.set_keep_alive_max_count(1000);  // the page's frames and posts on a few connections
  svr.set_read_timeout(5, 0);
  svr.set_write_timeout(5, 0);
  // Which Host a request may carry: on 127.0.0.1, this machine's own names only, so that a name DNS rebinding points
  // here (a page of another site reading the state) is refused; with --listen the token decides (students use any of
  // the machine's names). An Origin, when the browser sends one, must be this server's (a page of another site cannot
  // post to it).
  int bound_port = 0;
  auto ownHost = [&](const std::string& host) {
    if (!token.empty()) return true;
    const std::string p = ":" + std::to_string(bound_port);
    if (host.size() <= p.size() || host.compare(host.size() - p.size(), p.size(), p) != 0) return false;
    const std::string name = host.substr(0, host.size() - p.size());
    return name == "127.0.0.1" || name == "localhost" || name == "[::1]";
  };
  svr.set_pre_routing_handler([&](const httplib::Request& req, httplib::Response& res) {
    const std::string host = req.get_header_value("Host");
    if (!ownHost(host)) {
      replyError(res, 403, msgText("this lab answers only requests addressed to it (Host: ", "ce labo ne répond qu'aux "
                                   "requêtes qui lui sont adressées (Host : ") + host + ")");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (req.has_header("Origin") && req.get_header_value("Origin") != "http://" + host) {
      replyError(res, 403, msgText("a page of another site cannot use this lab (Origin: ",
                                   "une page d'un autre site ne peut pas se servir de ce labo (Origin : ") +
                               req.get_header_value("Origin") + ")");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (token.empty()) return httplib::Server::HandlerResponse::Unhandled;
    const std::string given =
        req.has_param("token") ? req.get_param_value("token") : req.get_header_value("X-Imubench-Token");
    if (given == token) return httplib::Server::HandlerResponse::Unhandled;
    replyError(res, 403, msgText("this lab needs the token its URL carries", "ce labo demande le jeton que porte son URL"));
    return httplib::Server::HandlerResponse::Handled;
  });
  // cpp-httplib's own refusals (404, 405, 413, a broken request) carry no body: each gets its message too.
  svr.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;
    std::string what = msgText("no such page or API: ", "pas de page ni d'API à cette adresse : ") + req.method + " " + req.path;
    if (res.status == 413) what = msgText("the request's body is over 16 KiB", "le corps de la requête dépasse 16 Kio");
    else if (res.status != 404) what = msgText("a malformed request", "une requête mal formée");
    res.set_content(dump({{"error", what}}), "application/json; charset=utf-8");
  });
  svr.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
    std::string what = "unknown error";
    try {
      std::rethrow_exception(ep);
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    replyError(res, 500, what);
  });
  for (const auto& f : files)
    svr.Get(f.path, [&f](const httplib::Request&, httplib::Response& res) {
      res.set_header("Cache-Control", "no-store");
      res.set_content(f.body, f.type.c_str());
    });
  svr.Get("/api/info", [&](const httplib::Request&, httplib::Response& res) {
    nlohmann::json j = lab.info();
    j["token_required"] = !token.empty();
    replyJson(res, j);
  });
  svr.Get("/api/state", [&](const httplib::Request&, httplib::Response& res) { replyJson(res, lab.state()); });
  // ?after=N: the first frame numbered above N, waiting up to a second for it (the page asks for the next frame as soon
  // as it has one: no polling delay).
  svr.Get("/api/frame.jpg", [&](const httplib::Request& req, httplib::Response& res) {
    std::string jpeg;
    long long n = 0, after = 0;
    double t = 0;
    if (req.has_param("after")) {
      const std::string a = req.get_param_value("after");
      char* end = nullptr;
      after = std::strtoll(a.c_str(), &end, 10);
      if (a.empty() || *end != '\0' || after < 0)
        return replyError(res, 400, msgText("after: expected a frame number", "after : un numéro d'image est attendu"));
    }
    const bool wait = req.has_param("after");
    if (wait && waiting_frames >= kMaxWaiting)
      return replyError(res, 503, msgText("too many frames waited for at once", "trop d'images attendues à la fois"));
    if (wait) ++waiting_frames;
    const bool got = lab.frame(jpeg, n, t, after, wait ? 1.0 : 0.0);
    if (wait) --waiting_frames;
    if (!got)
      return replyError(res, 503, after > 0 ? msgText("no newer frame within 1 s", "pas d'image plus récente en 1 s")
                                            : msgText("no frame rendered yet", "aucune image rendue pour l'instant"));
    res.set_header("Cache-Control", "no-store");
    res.set_header("X-Frame", std::to_string(n));
    char tb[32];
    std::snprintf(tb, sizeof(tb), "%.4f", t);
    res.set_header("X-Sim-Time", tb);
    res.set_content(jpeg, "image/jpeg");
  });
  // Server-Sent Events: the state 50 times a second, until the page goes or the lab stops. Each stream and each frame
  // waiting holds one of the pool's threads: at most kMaxWaiting of each, so the rest always has threads (503 beyond).
  svr.Get("/api/stream", [&](const httplib::Request&, httplib::Response& res) {
    if (streams >= kMaxWaiting)
      return replyError(res, 503, msgText("too many open pages (16 event streams)", "trop de pages ouvertes (16 flux d'événements)"));
    ++streams;
    res.set_header("Cache-Control", "no-store");
    res.set_chunked_content_provider("text/event-stream", [&lab](size_t, httplib::DataSink& sink) {
      const std::string event = "data: " + dump(lab.state()) + "\n\n";
      if (!sink.write(event.data(), event.size())) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      return !stopRequested() && lab.failure().empty();
    }, [&](bool) { --streams; });
  });
  auto post = [&](const char* path, nlohmann::json (LiveLab::*handler)(const nlohmann::json&)) {
    svr.Post(path, [&lab, handler](const httplib::Request& req, httplib::Response& res) {
      // JSON only: a cross-site form or no-cors fetch can send text/plain without asking, never application/json.
      const std::string type = req.get_header_value("Content-Type");
      if (type.compare(0, 16, "application/json") != 0)
        return replyError(res, 400, msgText("expected Content-Type: application/json", "Content-Type: application/json attendu"));
      if (req.body.size() > kMaxBody)
        return replyError(res, 400, msgText("the request's body is over 16 KiB", "le corps de la requête dépasse 16 Kio"));
      const nlohmann::json body = nlohmann::json::parse(req.body, nullptr, false);
      if (body.is_discarded())
        return replyError(res, 400, msgText("the request's body is not JSON", "le corps de la requête n'est pas du JSON"));
      try {
        replyJson(res, (lab.*handler)(body));
      } catch (const LiveRequestError& e) {
        replyError(res, 400, e.what());
      }
    });
  };
  post("/api/target", &LiveLab::setTargets);
  post("/api/press", &LiveLab::press);
  post("/api/impulse", &LiveLab::impulse);
  post("/api/record", &LiveLab::record);

  int port = o.port;
  if (port == 0) {
    port = svr.bind_to_any_port(o.listen.c_str());
    if (port < 0) port = 0;
  } else if (!svr.bind_to_port(o.listen.c_str(), port)) {
    port = 0;
  }
  bound_port = port;
  if (port <= 0)
    throw ScenarioError("--listen " + o.listen + " --port " + std::to_string(o.port) +
                        msgText(": cannot listen there (the port is taken or the address is not this machine's)",
                                " : écoute impossible (le port est pris ou l'adresse n'est pas celle de cette machine)"));
  lab.start();
  std::thread server([&] { svr.listen_after_bind(); });
  const std::string host = o.listen.find(':') != std::string::npos ? "[" + o.listen + "]" : o.listen;
  const std::string url = "http://" + host + ":" + std::to_string(port) + "/" + (token.empty() ? "" : "?token=" + token);
  std::printf(tr(L, "imubench live: %s (%s, %s); Ctrl-C stops it\n", "imubench live : %s (%s, %s) ; Ctrl-C pour arrêter\n"),
              url.c_str(), lab.scenario().name.c_str(), setupName(lab.scenario().setup));
  std::fflush(stdout);
  if (o.browser) {
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if (((display && *display) || (wayland && *wayland)) && inPath("xdg-open")) {
      std::thread([url] {  // a browser that xdg-open starts in the foreground must not hold the server
        try {
          ProcessOptions po;
          po.out = po.err = ProcessOptions::Out::Null;
          runProcess({"xdg-open", url}, po);
        } catch (...) {
        }
      }).detach();
    } else {
      std::printf("%s", tr(L, "  (no display here: open the URL in a browser)\n",
                           "  (pas d'écran ici : ouvrez l'URL dans un navigateur)\n"));
    }
  }
  std::string failure;
  while (!stopRequested()) {
    failure = lab.failure();
    if (!failure.empty()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  const bool dropped = lab.recording();
  svr.stop();
  server.join();
  lab.stop();
  if (dropped)
    std::fprintf(stderr, "%s", tr(L, "imubench: warning: the recording under way was not kept (stop it before Ctrl-C)\n",
                                  "imubench : avertissement : l'enregistrement en cours n'a pas été gardé (arrêtez-le "
                                  "avant Ctrl-C)\n"));
  if (!failure.empty()) throw SimError(failure);
  std::printf("%s", tr(L, "imubench live: stopped\n", "imubench live : arrêté\n"));
  return 0;
}

}  // namespace imubench
