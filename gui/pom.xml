<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 http://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>org.evojoint</groupId>
    <artifactId>evojoint-parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
  </parent>

  <artifactId>evojoint-gui</artifactId>
  <name>evojoint gui</name>
  <description>The desktop application: JavaFX views over toolkit-free ViewModels over the core.</description>

  <dependencies>
    <dependency>
      <groupId>org.evojoint</groupId>
      <artifactId>evojoint-core</artifactId>
    </dependency>
    <!-- ViewModels use javafx-base only (properties, observable collections); views use the controls and 3D -->
    <dependency>
      <groupId>org.openjfx</groupId>
      <artifactId>javafx-base</artifactId>
    </dependency>
    <dependency>
      <groupId>org.openjfx</groupId>
      <artifactId>javafx-graphics</artifactId>
    </dependency>
    <dependency>
      <groupId>org.openjfx</groupId>
      <artifactId>javafx-controls</artifactId>
    </dependency>
    <!-- the layering rules (src-test/gui/.../architecture) -->
    <dependency>
      <groupId>com.tngtech.archunit</groupId>
      <artifactId>archunit-junit5</artifactId>
      <scope>test</scope>
    </dependency>
    <!-- ArchUnit logs through SLF4J; without a provider every test run starts with three lines of warnings -->
    <dependency>
      <groupId>org.slf4j</groupId>
      <artifactId>slf4j-nop</artifactId>
      <scope>test</scope>
    </dependency>
    <!-- TestFX drives the views; Monocle runs them headless (17.0.10: the newest Monocle built for Java 17) -->
    <dependency>
      <groupId>org.testfx</groupId>
      <artifactId>testfx-junit5</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.testfx</groupId>
      <artifactId>testfx-core</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.testfx</groupId>
      <artifactId>openjfx-monocle</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <testSourceDirectory>${evojoint.testRoot}/gui/java</testSourceDirectory>
    <resources>
      <!-- version.properties (Help, About) -->
      <resource>
        <directory>src/main/resources</directory>
        <filtering>true</filtering>
      </resource>
      <!-- the sample configurations, for File, New from sample wherever the jar runs -->
      <resource>
        <directory>${project.basedir}/../samples</directory>
        <includes>
          <include>*.json</include>
        </includes>
        <targetPath>org/evojoint/gui/samples</targetPath>
      </resource>
    </resources>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <executions>
          <!-- ViewModel tests and TestFX view tests, headless under Monocle (software rendering, no 3D) -->
          <execution>
            <id>default-test</id>
            <configuration>
              <excludedGroups>scene3d</excludedGroups>
              <systemPropertyVariables>
                <testfx.robot>glass</testfx.robot>
                <testfx.headless>true</testfx.headless>
                <prism.order>sw</prism.order>
                <glass.platform>Monocle</glass.platform>
                <monocle.platform>Headless</monocle.platform>
                <java.awt.headless>true</java.awt.headless>
                <javafx.cachedir>${project.build.directory}/openjfx-cache</javafx.cachedir>
              </systemPropertyVariables>
            </configuration>
          </execution>
          <!-- 3D views: a real X display (Xvfb in CI) with the es2 pipeline, which Mesa's llvmpipe gets only when
               forced; without a display these tests are skipped unless EVOJOINT_REQUIRE_DISPLAY is set (CI sets it) -->
          <execution>
            <id>scene3d</id>
            <phase>test</phase>
            <goals><goal>test</goal></goals>
            <configuration>
              <groups>scene3d</groups>
              <systemPropertyVariables>
                <prism.forceGPU>true</prism.forceGPU>
                <javafx.cachedir>${project.build.directory}/openjfx-cache</javafx.cachedir>
              </systemPropertyVariables>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-shade-plugin</artifactId>
        <executions>
          <execution>
            <phase>package</phase>
            <goals><goal>shade</goal></goals>
            <configuration>
              <finalName>evojoint-gui</finalName>
              <createDependencyReducedPom>false</createDependencyReducedPom>
              <transformers>
                <!-- a plain class: a fat jar whose Main-Class extends Application fails with "JavaFX runtime
                     components are missing" -->
                <transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer">
                  <mainClass>org.evojoint.gui.Main</mainClass>
                </transformer>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ServicesResourceTransformer"/>
              </transformers>
              <filters>
                <filter>
                  <artifact>*:*</artifact>
                  <excludes>
                    <exclude>META-INF/*.SF</exclude>
                    <exclude>META-INF/*.DSA</exclude>
                    <exclude>META-INF/*.RSA</exclude>
                    <exclude>META-INF/MANIFEST.MF</exclude>
                    <exclude>module-info.class</exclude>
                    <exclude>META-INF/versions/*/module-info.class</exclude>
                  </excludes>
                </filter>
              </filters>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>
