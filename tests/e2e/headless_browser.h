// Headless Chromium driven over the DevTools protocol on a pipe (--remote-debugging-pipe:
// the browser reads NUL-terminated JSON commands on fd 3 and writes replies on fd 4), so a
// test can open a page, wait while it updates itself and read its DOM by evaluating
// JavaScript, click, and take screenshots. Test code only.
//
// Ownership: the HeadlessBrowser owns the browser process (killed when destroyed) and its
// pipes. Not thread-safe. Failure: every call returns a Status (the browser's error message,
// or DeadlineExceeded when it did not answer in time).
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"

namespace shepherd::testing {

class HeadlessBrowser {
 public:
  HeadlessBrowser() = default;
  HeadlessBrowser(const HeadlessBrowser&) = delete;
  HeadlessBrowser& operator=(const HeadlessBrowser&) = delete;
  ~HeadlessBrowser() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (to_browser_ >= 0) close(to_browser_);
    if (from_browser_ >= 0) close(from_browser_);
  }

  // Starts `chromium` with a fresh profile in `profile_dir`, a window of `width` x `height`.
  absl::Status Start(const std::string& chromium, const std::string& profile_dir, int width,
                     int height, const std::string& log_file) {
    int in[2], out[2];  // in: test -> browser (its fd 3); out: browser -> test (its fd 4)
    if (pipe(in) != 0 || pipe(out) != 0) return absl::InternalError("pipe failed");
    const std::vector<std::string> args = {
        chromium, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync",
        "--hide-scrollbars", "--user-data-dir=" + profile_dir,
        absl::StrCat("--window-size=", width, ",", height), "--remote-debugging-pipe",
        "about:blank"};
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    pid_ = fork();
    if (pid_ < 0) return absl::InternalError("fork failed");
    if (pid_ == 0) {
      const int log = open(log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (log >= 0) { dup2(log, 1); dup2(log, 2); }
      // Move the pipe ends out of the way of 3 and 4 first, then onto them.
      const int r = fcntl(in[0], F_DUPFD, 10), w = fcntl(out[1], F_DUPFD, 10);
      dup2(r, 3);
      dup2(w, 4);
      execv(argv[0], argv.data());
      _exit(127);
    }
    close(in[0]);
    close(out[1]);
    to_browser_ = in[1];
    from_browser_ = out[0];
    return absl::OkStatus();
  }

  // Opens `url` in a new tab and attaches to it (later calls act on that tab).
  absl::Status Open(const std::string& url) {
    auto target = Call("Target.createTarget", absl::StrCat("{\"url\":\"", url, "\"}"), false);
    if (!target.ok()) return target.status();
    const std::string target_id = Field(*target, "targetId");
    auto attached = Call("Target.attachToTarget",
                         absl::StrCat("{\"targetId\":\"", target_id, "\",\"flatten\":true}"), false);
    if (!attached.ok()) return attached.status();
    session_ = Field(*attached, "sessionId");
    if (session_.empty()) return absl::InternalError("no session: " + *attached);
    return absl::OkStatus();
  }

  // The value of the JavaScript `expression` in the page, converted with String(); a promise
  // is awaited.
  absl::StatusOr<std::string> Evaluate(const std::string& expression) {
    const std::string wrapped = absl::StrCat("Promise.resolve((() => ", expression, ")()).then(String)");
    auto reply = Call("Runtime.evaluate",
                      absl::StrCat("{\"expression\":", JsonString(wrapped),
                                   ",\"returnByValue\":true,\"awaitPromise\":true}"),
                      true);
    if (!reply.ok()) return reply.status();
    if (reply->find("\"exceptionDetails\"") != std::string::npos) {
      return absl::InternalError("the page threw: " + *reply);
    }
    return Field(*reply, "value");
  }

  // Clicks at page coordinates (x, y) with the left button.
  absl::Status Click(double x, double y) {
    for (const char* type : {"mousePressed", "mouseReleased"}) {
      auto r = Call("Input.dispatchMouseEvent",
                    absl::StrCat("{\"type\":\"", type, "\",\"x\":", x, ",\"y\":", y,
                                 ",\"button\":\"left\",\"clickCount\":1}"),
                    true);
      if (!r.ok()) return r.status();
    }
    return absl::OkStatus();
  }

  // A PNG of the tab's viewport written to `path`.
  absl::Status Screenshot(const std::string& path) {
    auto reply = Call("Page.captureScreenshot", "{\"format\":\"png\"}", true);
    if (!reply.ok()) return reply.status();
    std::string png;
    if (!absl::Base64Unescape(Field(*reply, "data"), &png)) return absl::InternalError("bad PNG");
    std::ofstream(path, std::ios::binary) << png;
    return absl::OkStatus();
  }

 private:
  static std::string JsonString(const std::string& text) {
    std::string out = "\"";
    for (const char c : text) {
      if (c == '"' || c == '\\') {
        out += '\\';
        out += c;
      } else if (static_cast<unsigned char>(c) < 0x20) {
        out += c == '\n' ? std::string("\\n") : std::string(" ");
      } else {
        out += c;
      }
    }
    return out + "\"";
  }

  // The string value of "name":"..." in a reply (JSON escapes \" \\ \n \u003c decoded).
  static std::string Field(const std::string& json, const std::string& name) {
    const std::string key = "\"" + name + "\":\"";
    const std::size_t at = json.find(key);
    if (at == std::string::npos) return "";
    std::string out;
    for (std::size_t i = at + key.size(); i < json.size() && json[i] != '"'; ++i) {
      if (json[i] == '\\' && i + 1 < json.size()) {
        const char c = json[++i];
        if (c == 'n') out += '\n';
        else if (c == 't') out += '\t';
        else if (c == 'u' && i + 4 < json.size()) {
          const int code = std::stoi(json.substr(i + 1, 4), nullptr, 16);
          out += code < 128 ? static_cast<char>(code) : '?';
          i += 4;
        } else out += c;
      } else {
        out += json[i];
      }
    }
    return out;
  }

  absl::StatusOr<std::string> Call(const std::string& method, const std::string& params,
                                   bool in_session) {
    const int id = next_id_++;
    std::string message = absl::StrCat("{\"id\":", id, ",\"method\":\"", method, "\",\"params\":",
                                       params);
    if (in_session) absl::StrAppend(&message, ",\"sessionId\":\"", session_, "\"");
    message += "}";
    message.push_back('\0');
    if (write(to_browser_, message.data(), message.size()) != static_cast<ssize_t>(message.size())) {
      return absl::UnavailableError("cannot write to the browser");
    }
    const std::string prefix = absl::StrCat("{\"id\":", id, ",");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    for (;;) {
      for (std::size_t end; (end = buffer_.find('\0')) != std::string::npos;) {
        std::string reply = buffer_.substr(0, end);
        buffer_.erase(0, end + 1);
        if (reply.rfind(prefix, 0) != 0) continue;  // an event or another reply
        if (reply.find("\"error\":{") != std::string::npos) {
          return absl::InternalError(method + ": " + reply);
        }
        return reply;
      }
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return absl::DeadlineExceededError(method + ": no reply in 30 s");
      pollfd p{from_browser_, POLLIN, 0};
      if (poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
      char chunk[65536];
      const ssize_t n = read(from_browser_, chunk, sizeof(chunk));
      if (n <= 0) return absl::UnavailableError(method + ": the browser closed its pipe");
      buffer_.append(chunk, n);
    }
  }

  pid_t pid_ = -1;
  int to_browser_ = -1;
  int from_browser_ = -1;
  int next_id_ = 1;
  std::string session_;
  std::string buffer_;
};

}  // namespace shepherd::testing
