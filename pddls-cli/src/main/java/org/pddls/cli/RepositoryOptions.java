package org.pddls.cli;

import java.io.IOException;
import java.io.Reader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Map;
import java.util.Properties;
import org.pddls.repository.RemoteEndpoint;
import org.pddls.repository.RepositoryException;
import org.pddls.repository.SkillRepository;
import picocli.CommandLine.Option;

/**
 * Where a skill repository is and how to reach it: {@code --repo DIR} (embedded TDB2) or {@code --repo
 * http(s)://host/dataset} (a SPARQL 1.1 + Graph Store Protocol endpoint). Credentials come from {@code
 * --credentials FILE} or {@code PDDLS_REPO_USER}/{@code PDDLS_REPO_PASSWORD}, never from the command line.
 */
final class RepositoryOptions {

  /** The environment credentials are read from; tests replace it. */
  static Map<String, String> environment = System.getenv();

  @Option(names = "--repo", paramLabel = "DIR|URL",
      description = "The skill repository: a folder (embedded TDB2, created if missing) or a dataset URL"
          + " http(s)://host/dataset (SPARQL 1.1 query, update and Graph Store Protocol).")
  String repo;

  @Option(names = "--credentials", paramLabel = "FILE",
      description = "For an endpoint: a properties file with user=... and password=... (else"
          + " PDDLS_REPO_USER and PDDLS_REPO_PASSWORD).")
  Path credentials;

  @Option(names = "--query-endpoint", paramLabel = "URL", description = "Default: DATASET/query.")
  String queryEndpoint;

  @Option(names = "--update-endpoint", paramLabel = "URL", description = "Default: DATASET/update.")
  String updateEndpoint;

  @Option(names = "--data-endpoint", paramLabel = "URL", description = "Graph Store Protocol; default: DATASET/data.")
  String dataEndpoint;

  @Option(names = "--connect-timeout", paramLabel = "SECONDS", defaultValue = "10",
      description = "For an endpoint: how long to wait for a connection (default: ${DEFAULT-VALUE}).")
  long connectTimeout;

  @Option(names = "--read-timeout", paramLabel = "SECONDS", defaultValue = "60",
      description = "For an endpoint: how long to wait for one answer (default: ${DEFAULT-VALUE}).")
  long readTimeout;

  boolean given() {
    return repo != null;
  }

  /** Opens the repository; a {@link RepositoryException} (exit 2) when it cannot be reached or opened. */
  SkillRepository open() {
    if (connectTimeout <= 0 || readTimeout <= 0) {
      throw new RepositoryException("--read-timeout", "bad-timeout", "timeouts must be positive numbers of seconds", "");
    }
    if (!RemoteEndpoint.isEndpoint(repo)) {
      return SkillRepository.open(Path.of(repo));
    }
    RemoteEndpoint.Builder b = RemoteEndpoint.builder(repo)
        .query(queryEndpoint).update(updateEndpoint).data(dataEndpoint)
        .connectTimeout(Duration.ofSeconds(connectTimeout)).readTimeout(Duration.ofSeconds(readTimeout));
    String[] userPassword = credentials();
    if (userPassword != null) {
      b.credentials(userPassword[0], userPassword[1]);
    }
    return SkillRepository.connect(b.build());
  }

  private String[] credentials() {
    if (credentials != null) {
      Properties p = new Properties();
      try (Reader r = Files.newBufferedReader(credentials, StandardCharsets.UTF_8)) {
        p.load(r);
      } catch (IOException e) {
        throw new RepositoryException(credentials.toString(), "cannot-read", "cannot read the credentials file",
            "check the path");
      }
      String user = p.getProperty("user");
      String password = p.getProperty("password");
      if (user == null || password == null) {
        throw new RepositoryException(credentials.toString(), "repo-bad-credentials",
            "the credentials file needs both user=... and password=...", "add the missing line");
      }
      return new String[] {user, password};
    }
    String user = environment.get("PDDLS_REPO_USER");
    String password = environment.get("PDDLS_REPO_PASSWORD");
    if (user != null && password != null) {
      return new String[] {user, password};
    }
    return null;
  }
}
