package org.pddls.jena.context;

import java.net.URI;
import java.net.URISyntaxException;
import java.net.URLDecoder;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.regex.Pattern;

/**
 * An allowed remote prefix ({@code --allow-remote}), compared with an IRI component by component, never as
 * text: the same scheme, the same host (case-insensitive), the same port (the scheme's default when none is
 * written), and a path that is the prefix's path or lies under it at a segment boundary, both with their
 * {@code .} and {@code ..} segments resolved. IRIs with user information ({@code https://host@other/}) are
 * never admitted: whose host is meant is what the trick is about. Segments are compared percent-decoded
 * ({@code %2e%2e} is {@code ..}); a path that encodes a slash, a backslash or a percent sign ({@code %2f},
 * {@code %5c}, {@code %25}) is never admitted, since servers disagree on whether such a segment is one
 * segment or climbs out of the folder. A prefix that is not an absolute hierarchical IRI with a host admits
 * nothing.
 */
public final class RemotePrefix {

  private static final Pattern AMBIGUOUS_ESCAPE = Pattern.compile("%(2[fF]|5[cC]|25)");

  private final String scheme;
  private final String host;
  private final int port;
  private final List<String> segments;
  /** Whether the prefix's path ends in "/": then only paths under it match, not the folder itself. */
  private final boolean folder;

  private RemotePrefix(String scheme, String host, int port, List<String> segments, boolean folder) {
    this.scheme = scheme;
    this.host = host;
    this.port = port;
    this.segments = segments;
    this.folder = folder;
  }

  /** The prefix, or empty when it is not one (relative, no host, user information, a query). */
  public static Optional<RemotePrefix> parse(String prefix) {
    Optional<Parts> p = Parts.of(prefix);
    if (p.isEmpty() || p.get().query) {
      return Optional.empty();
    }
    Parts parts = p.get();
    return Optional.of(new RemotePrefix(parts.scheme, parts.host, parts.port, parts.segments, parts.trailingSlash));
  }

  /** Whether {@code iri} is under this prefix. */
  public boolean admits(String iri) {
    Optional<Parts> p = Parts.of(iri);
    if (p.isEmpty()) {
      return false;
    }
    Parts parts = p.get();
    if (!parts.scheme.equals(scheme) || !parts.host.equals(host) || parts.port != port) {
      return false;
    }
    List<String> path = parts.segments;
    if (path.size() < segments.size()) {
      return false;
    }
    if (!path.subList(0, segments.size()).equals(segments)) {
      return false;
    }
    // "https://h/a/" admits /a/x, not /a itself; "https://h/a" admits /a and /a/x, not /ab.
    return !folder || path.size() > segments.size() || parts.trailingSlash;
  }

  /** The components that are compared. */
  private record Parts(String scheme, String host, int port, List<String> segments, boolean trailingSlash,
      boolean query) {

    static Optional<Parts> of(String text) {
      URI uri;
      try {
        uri = new URI(text.trim());
      } catch (URISyntaxException e) {
        return Optional.empty();
      }
      if (!uri.isAbsolute() || uri.isOpaque() || uri.getRawUserInfo() != null) {
        return Optional.empty();
      }
      String host = uri.getHost();
      if (host == null || uri.getRawAuthority() == null || uri.getRawAuthority().contains("@")) {
        return Optional.empty();
      }
      String scheme = uri.getScheme().toLowerCase(Locale.ROOT);
      int port = uri.getPort() >= 0 ? uri.getPort() : defaultPort(scheme);
      String rawPath = uri.getRawPath() == null ? "" : uri.getRawPath();
      if (AMBIGUOUS_ESCAPE.matcher(rawPath).find()) {
        return Optional.empty();
      }
      List<String> segments = new ArrayList<>();
      for (String s : rawPath.split("/", -1)) {
        String decoded = decode(s);
        if (s.isEmpty() || decoded.equals(".")) {
          continue;
        }
        if (decoded.equals("..")) {
          if (!segments.isEmpty()) {
            segments.remove(segments.size() - 1);
          }
          continue;
        }
        segments.add(decoded);
      }
      boolean trailing = rawPath.isEmpty() || rawPath.endsWith("/") || rawPath.endsWith("/.")
          || rawPath.endsWith("/..");
      return Optional.of(new Parts(scheme, host.toLowerCase(Locale.ROOT), port, List.copyOf(segments), trailing,
          uri.getRawQuery() != null));
    }

    /** The segment as a server reads it: {@code %2e} is a dot, {@code %61} an {@code a}. */
    private static String decode(String segment) {
      return URLDecoder.decode(segment.replace("+", "%2B"), StandardCharsets.UTF_8);
    }

    private static int defaultPort(String scheme) {
      return switch (scheme) {
        case "https", "wss" -> 443;
        case "http", "ws" -> 80;
        default -> -1;
      };
    }
  }
}
