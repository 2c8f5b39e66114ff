package org.pddls.cli;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.atomic.AtomicBoolean;
import org.pddls.repository.SkillRepository;
import org.pddls.server.PlanningServer;
import org.pddls.server.RepositorySkills;
import org.pddls.server.ServerSettings;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * {@code pddls serve}: the planning service ({@link PlanningServer}) until SIGTERM or SIGINT, which stop it
 * gracefully (exit 0). The first line on stdout is exactly {@code pddls serve: listening on URL}.
 */
@Command(
    name = "serve",
    mixinStandardHelpOptions = true,
    description = {
      "Run the planning service: POST /plan (as 'pddls plan', JSON in and out), /jobs, /resolve, /validate,"
          + " /ask; GET /planners, /health, /metrics, /openapi.json, and a page at / to try it.",
      "With --repo: GET /skills (as 'pddls repo list --format json'), POST /domains and DELETE /domains/NAME"
          + " (as 'pddls repo add/remove'; they need --token-file and the token), and a folder's dataset"
          + " read-only at /repo/sparql and /repo/data.",
      "Each worker keeps a warm resolver over the --kb knowledge; requests add their own scene knowledge"
          + " for that request only.",
      "The first line on stdout is 'pddls serve: listening on http://HOST:PORT/'. SIGTERM stops it"
          + " gracefully (exit 0).",
      "Exit status: 0 stopped, 2 bad input (a knowledge file, an open address without --token-file),"
          + " 1 internal error."
    },
    footerHeading = "%nExamples:%n",
    footer = {
      "  pddls serve --kb pegs-and-holes.ttl --port 8080",
      "  pddls serve --bind 0.0.0.0 --token-file /etc/pddls/token --workers 4"
    })
final class ServeCommand extends CliCommand {

  @Option(names = "--kb", paramLabel = "FILE", split = ",",
      description = "The server's warm knowledge (repeatable, or comma-separated).")
  List<Path> kbFiles = new ArrayList<>();

  @Option(names = "--bind", paramLabel = "ADDRESS", defaultValue = ServerSettings.LOOPBACK,
      description = "The address to listen on (default: ${DEFAULT-VALUE}); any other needs --token-file.")
  String bind;

  @Option(names = "--port", paramLabel = "PORT", defaultValue = "8080",
      description = "The TCP port; 0 picks a free one (default: ${DEFAULT-VALUE}).")
  int port;

  @Option(names = "--token-file", paramLabel = "FILE",
      description = "A file holding the bearer token that POST and DELETE requests must send"
          + " (Authorization: Bearer TOKEN).")
  Path tokenFile;

  @Option(names = "--workers", paramLabel = "N",
      description = "Planning threads, each with its own warm resolver (default: the number of cores).")
  Integer workers;

  @Option(names = "--max-body", paramLabel = "SIZE", defaultValue = "16m", converter = ByteSize.class,
      description = "The largest request body, bytes or with k, m, g (default: ${DEFAULT-VALUE}); 413 above.")
  long maxBody;

  @Option(names = "--max-queue", paramLabel = "N", defaultValue = "64",
      description = "Requests waiting for a worker before new ones get 503 (default: ${DEFAULT-VALUE}).")
  int maxQueue;

  @Option(names = "--cors", paramLabel = "ORIGIN",
      description = "Allow cross-origin requests from ORIGIN (default: none).")
  String cors;

  @Option(names = "--job-expiry", paramLabel = "SECONDS", defaultValue = "600", converter = Seconds.class,
      description = "How long a finished job's answer is kept (default: ${DEFAULT-VALUE}); 410 after.")
  Duration jobExpiry;

  @Option(names = "--grace", paramLabel = "SECONDS", defaultValue = "10", converter = Seconds.class,
      description = "On SIGTERM, how long running requests may finish before they are cancelled"
          + " (default: ${DEFAULT-VALUE}).")
  Duration grace;

  @Mixin RepositoryOptions repository = new RepositoryOptions();

  @Override
  protected int run(Reporter reporter) {
    ServerSettings.Builder settings = ServerSettings.builder().bind(bind).port(port).maxQueue(maxQueue)
        .jobExpiry(jobExpiry).shutdownGrace(grace);
    if (port < 0 || port > 65535) {
      reporter.error("--port", "bad-port", "--port must be 0 to 65535", "0 picks a free port");
    }
    if (workers != null && workers < 1) {
      reporter.error("--workers", "bad-workers", "--workers must be at least 1", "");
    }
    if (maxQueue < 0) {
      reporter.error("--max-queue", "bad-max-queue", "--max-queue must not be negative", "");
    }
    if (maxBody < 1) {
      reporter.error("--max-body", "bad-max-body", "--max-body must be positive", "e.g. --max-body 16m");
    }
    if (tokenFile != null) {
      String token = token(reporter);
      if (token != null) {
        settings.token(token);
      }
    }
    if (reporter.hasErrors()) {
      return ExitCodes.BAD_INPUT;
    }
    if (workers != null) {
      settings.workers(workers);
    }
    settings.maxBody(maxBody);
    if (cors != null) {
      settings.cors(cors);
    }
    kbFiles.forEach(settings::knowledge);
    SkillRepository skills = repository.given() ? repository.open() : null;
    RepositorySkills source = skills == null ? null : new RepositorySkills(skills);
    PlanningServer server = PlanningServer.start(settings.build(), Optional.ofNullable(source));
    out().println("pddls serve: listening on " + server.uri());
    out().flush();
    CountDownLatch stopped = new CountDownLatch(1);
    AtomicBoolean stopping = new AtomicBoolean();
    Runnable stop = () -> {
      if (stopping.compareAndSet(false, true)) {
        server.close();
        if (skills != null) {
          skills.close();
        }
        stopped.countDown();
      }
    };
    Signals.onTermination(stop);
    try {
      stopped.await();
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
      server.close();
    }
    return ExitCodes.OK;
  }

  private String token(Reporter reporter) {
    try {
      String token = Files.readString(tokenFile, StandardCharsets.UTF_8).strip();
      if (token.isEmpty() || token.contains("\n")) {
        reporter.error(tokenFile.toString(), "bad-token-file", "the token file must hold one token on one line",
            "e.g. openssl rand -hex 32 > " + tokenFile);
        return null;
      }
      return token;
    } catch (IOException e) {
      reporter.error(tokenFile.toString(), "cannot-read", "cannot read the token file", "check the path");
      return null;
    }
  }
}
