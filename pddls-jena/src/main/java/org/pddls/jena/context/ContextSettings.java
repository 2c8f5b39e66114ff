package org.pddls.jena.context;

import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.Set;
import javax.net.ssl.SSLContext;

/**
 * How context references are loaded. The default loads nothing: no catalog, no folder, no remote prefix, so
 * any reference is refused with a diagnostic. Immutable; build with {@link #builder()}.
 *
 * @param catalog an OASIS XML catalog ({@code catalog-v001.xml}) mapping context IRIs to local files, or null
 * @param remotePrefixes IRI prefixes that may be fetched over https (never http, never redirected)
 * @param folders folders whose files {@code file:} references (and relative file names) may read
 * @param timeout connect and read timeout of one remote fetch: its whole answer, body included
 * @param maxDocumentBytes the largest context document read, local or remote
 * @param knownSchemes IRI schemes that a bare {@code scheme:rest} may use without being taken for an
 *     undefined prefix (lower case)
 * @param sslContext the TLS trust for remote fetches, or null for the JDK default (e.g. a corporate CA)
 */
public record ContextSettings(
    Path catalog,
    List<String> remotePrefixes,
    List<Path> folders,
    Duration timeout,
    long maxDocumentBytes,
    Set<String> knownSchemes,
    SSLContext sslContext) {

  /** Schemes of absolute IRIs seen in practice; {@code uri} is IBM's. */
  public static final Set<String> DEFAULT_SCHEMES =
      Set.of(
          "http", "https", "urn", "uri", "file", "mailto", "tag", "data", "info", "ftp", "ws", "wss",
          "tel", "geo", "did", "doi", "ipfs", "jar", "about", "iri", "pddl", "pddls", "blob", "ni");

  public static final ContextSettings DEFAULT = builder().build();

  public ContextSettings {
    remotePrefixes = List.copyOf(remotePrefixes);
    folders = List.copyOf(folders);
    Objects.requireNonNull(timeout, "timeout");
    knownSchemes = Set.copyOf(knownSchemes);
  }

  /**
   * Why {@code prefix} cannot be an allowed remote prefix, or empty when it can: an absolute https IRI with
   * a host and no user information or query. A prefix that cannot be one admits nothing.
   */
  public static java.util.Optional<String> remotePrefixProblem(String prefix) {
    if (org.pddls.jena.context.RemotePrefix.parse(prefix).isEmpty()) {
      return java.util.Optional.of("not an absolute IRI with a host (and without user information or query)");
    }
    if (!prefix.trim().toLowerCase(Locale.ROOT).startsWith("https:")) {
      return java.util.Optional.of("only https IRIs are fetched");
    }
    return java.util.Optional.empty();
  }

  public static Builder builder() {
    return new Builder();
  }

  public Builder toBuilder() {
    Builder b = new Builder();
    b.catalog = catalog;
    b.remotePrefixes.addAll(remotePrefixes);
    b.folders.addAll(folders);
    b.timeout = timeout;
    b.maxDocumentBytes = maxDocumentBytes;
    b.knownSchemes.clear();
    b.knownSchemes.addAll(knownSchemes);
    b.sslContext = sslContext;
    return b;
  }

  /** Builds {@link ContextSettings}; not thread-safe. */
  public static final class Builder {
    private Path catalog;
    private final List<String> remotePrefixes = new ArrayList<>();
    private final List<Path> folders = new ArrayList<>();
    private Duration timeout = Duration.ofSeconds(10);
    private long maxDocumentBytes = 1L << 20;
    private final Set<String> knownSchemes = new LinkedHashSet<>(DEFAULT_SCHEMES);
    private SSLContext sslContext;

    private Builder() {}

    public Builder catalog(Path value) {
      this.catalog = value;
      return this;
    }

    /** Allows fetching context IRIs that start with {@code prefix} (must be an https IRI to be used). */
    public Builder allowRemote(String prefix) {
      remotePrefixes.add(Objects.requireNonNull(prefix, "prefix"));
      return this;
    }

    public Builder allowFolder(Path folder) {
      folders.add(folder.toAbsolutePath().normalize());
      return this;
    }

    public Builder timeout(Duration value) {
      this.timeout = value;
      return this;
    }

    public Builder maxDocumentBytes(long value) {
      this.maxDocumentBytes = value;
      return this;
    }

    public Builder knownScheme(String scheme) {
      knownSchemes.add(scheme.toLowerCase(Locale.ROOT));
      return this;
    }

    public Builder sslContext(SSLContext value) {
      this.sslContext = value;
      return this;
    }

    public ContextSettings build() {
      return new ContextSettings(
          catalog, remotePrefixes, folders, timeout, maxDocumentBytes, knownSchemes, sslContext);
    }
  }
}
