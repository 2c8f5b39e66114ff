<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <!-- Parent and aggregator: every version is pinned here, once. -->
  <groupId>org.pddls</groupId>
  <artifactId>pddls-parent</artifactId>
  <version>0.1.0-SNAPSHOT</version>
  <packaging>pom</packaging>
  <name>PDDLS parent</name>
  <description>Linked PDDL: PDDL domains and problems whose symbols are bound to IRIs.</description>

  <modules>
    <module>pddls-core</module>
    <module>pddls-jena</module>
    <module>pddls-cli</module>
    <module>pddls-bench</module>
  </modules>

  <properties>
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <project.reporting.outputEncoding>UTF-8</project.reporting.outputEncoding>

    <antlr.version>4.13.2</antlr.version>
    <jena.version>5.6.0</jena.version>
    <junit.version>5.14.5</junit.version>
    <jqwik.version>1.9.3</jqwik.version>
    <picocli.version>4.7.7</picocli.version>
    <slf4j.version>2.0.17</slf4j.version>
    <jmh.version>1.37</jmh.version>
    <pddl4j.version>3.8.3</pddl4j.version>
    <json-schema-validator.version>3.0.9</json-schema-validator.version>

    <!-- The shared scenarios in src/test (used by several modules) and the IPC corpus. -->
    <pddls.fixtures>${maven.multiModuleProjectDirectory}/src/test/resources</pddls.fixtures>
    <pddls.corpus>${maven.multiModuleProjectDirectory}/../shared/corpus</pddls.corpus>
    <!-- Slow suites (JUnit tag "slow") run only with -Pslow. -->
    <pddls.excludedGroups>slow</pddls.excludedGroups>
    <pddls.target>target</pddls.target>
  </properties>

  <dependencyManagement>
    <dependencies>
      <dependency>
        <groupId>org.apache.jena</groupId>
        <artifactId>jena-bom</artifactId>
        <version>${jena.version}</version>
        <type>pom</type>
        <scope>import</scope>
      </dependency>
      <dependency>
        <groupId>org.junit</groupId>
        <artifactId>junit-bom</artifactId>
        <version>${junit.version}</version>
        <type>pom</type>
        <scope>import</scope>
      </dependency>
      <dependency>
        <groupId>org.pddls</groupId>
        <artifactId>pddls-core</artifactId>
        <version>${project.version}</version>
      </dependency>
      <dependency>
        <groupId>org.pddls</groupId>
        <artifactId>pddls-jena</artifactId>
        <version>${project.version}</version>
      </dependency>
      <dependency>
        <groupId>org.antlr</groupId>
        <artifactId>antlr4-runtime</artifactId>
        <version>${antlr.version}</version>
      </dependency>
      <dependency>
        <groupId>info.picocli</groupId>
        <artifactId>picocli</artifactId>
        <version>${picocli.version}</version>
      </dependency>
      <dependency>
        <groupId>org.slf4j</groupId>
        <artifactId>slf4j-api</artifactId>
        <version>${slf4j.version}</version>
      </dependency>
      <dependency>
        <groupId>org.slf4j</groupId>
        <artifactId>slf4j-simple</artifactId>
        <version>${slf4j.version}</version>
      </dependency>
      <dependency>
        <groupId>net.jqwik</groupId>
        <artifactId>jqwik</artifactId>
        <version>${jqwik.version}</version>
      </dependency>
      <dependency>
        <groupId>org.openjdk.jmh</groupId>
        <artifactId>jmh-core</artifactId>
        <version>${jmh.version}</version>
      </dependency>
      <dependency>
        <!-- Test only: validates PDDL-JSON against its JSON Schema (draft 2020-12); Jackson 3, so no clash with Jena. -->
        <groupId>com.networknt</groupId>
        <artifactId>json-schema-validator</artifactId>
        <version>${json-schema-validator.version}</version>
      </dependency>
      <dependency>
        <groupId>com.github.pellierd</groupId>
        <artifactId>pddl4j</artifactId>
        <version>${pddl4j.version}</version>
      </dependency>
    </dependencies>
  </dependencyManagement>

  <build>
    <!-- -Dpddls.target=DIR lets parallel builds of one checkout keep out of each other's way. -->
    <directory>${project.basedir}/${pddls.target}</directory>
    <pluginManagement>
      <plugins>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-compiler-plugin</artifactId>
          <version>3.13.0</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-surefire-plugin</artifactId>
          <version>3.5.2</version>
          <configuration>
            <systemPropertyVariables>
              <pddls.fixtures>${pddls.fixtures}</pddls.fixtures>
              <pddls.corpus>${pddls.corpus}</pddls.corpus>
            </systemPropertyVariables>
            <excludedGroups>${pddls.excludedGroups}</excludedGroups>
            <trimStackTrace>true</trimStackTrace>
          </configuration>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-jar-plugin</artifactId>
          <version>3.4.2</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-shade-plugin</artifactId>
          <version>3.6.0</version>
        </plugin>
        <plugin>
          <groupId>org.antlr</groupId>
          <artifactId>antlr4-maven-plugin</artifactId>
          <version>${antlr.version}</version>
        </plugin>
        <plugin>
          <groupId>org.codehaus.mojo</groupId>
          <artifactId>exec-maven-plugin</artifactId>
          <version>3.5.0</version>
        </plugin>
      </plugins>
    </pluginManagement>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-enforcer-plugin</artifactId>
        <version>3.5.0</version>
        <executions>
          <execution>
            <id>enforce</id>
            <goals><goal>enforce</goal></goals>
            <configuration>
              <rules>
                <dependencyConvergence/>
                <requireJavaVersion><version>[17,)</version></requireJavaVersion>
                <requireMavenVersion><version>[3.8,)</version></requireMavenVersion>
                <bannedDependencies>
                  <excludes>
                    <!-- Log4Shell: nothing below 2.17.1 anywhere in the build. -->
                    <exclude>org.apache.logging.log4j:log4j-core:[,2.17.1)</exclude>
                  </excludes>
                </bannedDependencies>
              </rules>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>

  <profiles>
    <!-- mvn -Pslow verify: everything, slow suites included. -->
    <profile>
      <id>slow</id>
      <properties><pddls.excludedGroups></pddls.excludedGroups></properties>
    </profile>
  </profiles>
</project>
