package org.pddls.repository;

import java.net.URI;
import java.time.Duration;
import java.util.Objects;

/**
 * A SPARQL 1.1 store with the Graph Store Protocol (Fuseki, GraphDB, Virtuoso, Neptune) holding a skill
 * repository. The query, update and data endpoints default to Fuseki's names under the dataset URL
 * ({@code DATASET/query}, {@code DATASET/update}, {@code DATASET/data}); each may be overridden with an
 * absolute URL. Credentials (HTTP basic) are never part of {@link #toString()} nor of any message.
 *
 * @param dataset the dataset URL, {@code http(s)://host[:port]/dataset}
 * @param query the SPARQL query endpoint
 * @param update the SPARQL update endpoint
 * @param data the Graph Store Protocol endpoint
 * @param user the user name, or null for none
 * @param password the password, or null for none
 * @param connectTimeout how long to wait for a connection
 * @param readTimeout how long to wait for an answer to one request
 */
public record RemoteEndpoint(URI dataset, URI query, URI update, URI data, String user, String password,
    Duration connectTimeout, Duration readTimeout) {

  public static final Duration DEFAULT_CONNECT_TIMEOUT = Duration.ofSeconds(10);
  public static final Duration DEFAULT_READ_TIMEOUT = Duration.ofSeconds(60);

  public RemoteEndpoint {
    Objects.requireNonNull(dataset, "dataset");
    Objects.requireNonNull(query, "query");
    Objects.requireNonNull(update, "update");
    Objects.requireNonNull(data, "data");
    Objects.requireNonNull(connectTimeout, "connectTimeout");
    Objects.requireNonNull(readTimeout, "readTimeout");
    if ((user == null) != (password == null)) {
      throw new IllegalArgumentException("give both a user and a password, or neither");
    }
  }

  /** True for {@code http://} and {@code https://} locations: the ones that name an endpoint. */
  public static boolean isEndpoint(String location) {
    return location.startsWith("http://") || location.startsWith("https://");
  }

  public static Builder builder(String datasetUrl) {
    return new Builder(datasetUrl);
  }

  public boolean hasCredentials() {
    return user != null;
  }

  @Override
  public String toString() {
    return dataset.toString();
  }

  /** Builds a {@link RemoteEndpoint}; the endpoints not set are derived from the dataset URL. */
  public static final class Builder {
    private final URI dataset;
    private URI query;
    private URI update;
    private URI data;
    private String user;
    private String password;
    private Duration connectTimeout = DEFAULT_CONNECT_TIMEOUT;
    private Duration readTimeout = DEFAULT_READ_TIMEOUT;

    private Builder(String datasetUrl) {
      String trimmed = datasetUrl.endsWith("/") ? datasetUrl.substring(0, datasetUrl.length() - 1) : datasetUrl;
      URI uri;
      try {
        uri = URI.create(trimmed);
      } catch (IllegalArgumentException e) {
        throw new RepositoryException(datasetUrl, "repo-bad-url", "not a URL: " + e.getMessage(),
            "give http(s)://host[:port]/dataset");
      }
      if (!isEndpoint(trimmed) || uri.getHost() == null) {
        throw new RepositoryException(datasetUrl, "repo-bad-url", "not an http(s) dataset URL",
            "give http(s)://host[:port]/dataset");
      }
      this.dataset = uri;
    }

    public Builder query(String url) {
      this.query = url == null ? null : URI.create(url);
      return this;
    }

    public Builder update(String url) {
      this.update = url == null ? null : URI.create(url);
      return this;
    }

    public Builder data(String url) {
      this.data = url == null ? null : URI.create(url);
      return this;
    }

    public Builder credentials(String userName, String secret) {
      this.user = userName;
      this.password = secret;
      return this;
    }

    public Builder connectTimeout(Duration value) {
      this.connectTimeout = Objects.requireNonNull(value, "connectTimeout");
      return this;
    }

    public Builder readTimeout(Duration value) {
      this.readTimeout = Objects.requireNonNull(value, "readTimeout");
      return this;
    }

    public RemoteEndpoint build() {
      String base = dataset.toString();
      return new RemoteEndpoint(dataset,
          query != null ? query : URI.create(base + "/query"),
          update != null ? update : URI.create(base + "/update"),
          data != null ? data : URI.create(base + "/data"),
          user, password, connectTimeout, readTimeout);
    }
  }
}
