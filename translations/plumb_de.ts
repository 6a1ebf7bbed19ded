<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>ParameterCatalog</name>
    <message>
        <source>Coarse cell size for the geometry-presence filter</source>
        <translation>Grobe Zellgröße des Geometrie-Filters</translation>
    </message>
    <message>
        <source>Probe lattice spacing</source>
        <translation>Abstand des Sondenrasters</translation>
    </message>
    <message>
        <source>Rays cast per probe for the inner shell</source>
        <translation>Strahlen je Sonde für die Innenhülle</translation>
    </message>
    <message>
        <source>Base voxel size (ICP level)</source>
        <translation>Basis-Voxelgröße (ICP-Ebene)</translation>
    </message>
    <message>
        <source>Fine voxel size (precision RANSAC level)</source>
        <translation>Feine Voxelgröße (Präzisions-RANSAC-Ebene)</translation>
    </message>
    <message>
        <source>Coarse voxel size (room search level)</source>
        <translation>Grobe Voxelgröße (Raumsuch-Ebene)</translation>
    </message>
    <message>
        <source>Normal radius as a multiple of the level&apos;s voxel</source>
        <translation>Normalenradius als Vielfaches des Voxels der Ebene</translation>
    </message>
    <message>
        <source>Nearest points used for a normal</source>
        <translation>Nächste Punkte für eine Normale</translation>
    </message>
    <message>
        <source>FPFH radius as a multiple of the level&apos;s voxel</source>
        <translation>FPFH-Radius als Vielfaches des Voxels der Ebene</translation>
    </message>
    <message>
        <source>Probes closer than this to a surface are dropped</source>
        <translation>Sonden, die einer Fläche näher sind, werden verworfen</translation>
    </message>
    <message>
        <source>Probes higher above the floor join the room below them</source>
        <translation>Höhere Sonden über dem Boden gehören zum Raum darunter</translation>
    </message>
    <message>
        <source>Longest probe-to-probe sight line tested</source>
        <translation>Längste geprüfte Sichtlinie zwischen Sonden</translation>
    </message>
    <message>
        <source>Sight lines sampled per probe</source>
        <translation>Abgetastete Sichtlinien je Sonde</translation>
    </message>
    <message>
        <source>Share of sight lines seen between two clusters to merge them</source>
        <translation>Anteil sichtbarer Linien zwischen zwei Gruppen, um sie zu vereinen</translation>
    </message>
    <message>
        <source>Modularity resolution of the room clustering (higher: smaller rooms)</source>
        <translation>Modularitätsauflösung der Raumgruppierung (höher: kleinere Räume)</translation>
    </message>
    <message>
        <source>Smaller clusters join a neighbour or are dropped</source>
        <translation>Kleinere Gruppen schließen sich einem Nachbarn an oder werden verworfen</translation>
    </message>
    <message>
        <source>Longest shell ray kept (0 = no limit)</source>
        <translation>Längster behaltener Hüllstrahl (0 = keine Grenze)</translation>
    </message>
    <message>
        <source>Random seed for ray directions and sight lines</source>
        <translation>Zufallsstartwert für Strahlrichtungen und Sichtlinien</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>Add a headset</source>
        <translation>Headset hinzufügen</translation>
    </message>
    <message>
        <source>The Device Portal address: https://IP on Wi-Fi, http://127.0.0.1:10080 over USB</source>
        <translation>Die Device-Portal-Adresse: https://IP über WLAN, http://127.0.0.1:10080 über USB</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Address</source>
        <translation>Adresse</translation>
    </message>
    <message>
        <source>User</source>
        <translation>Benutzer</translation>
    </message>
    <message>
        <source>Device Portal password</source>
        <translation>Device-Portal-Passwort</translation>
    </message>
    <message>
        <source>Password for %1 (kept only while Plumb Studio runs):</source>
        <translation>Passwort für %1 (nur gespeichert, solange Plumb Studio läuft):</translation>
    </message>
    <message>
        <source>Trust this headset?</source>
        <translation>Diesem Headset vertrauen?</translation>
    </message>
    <message>
        <source>&lt;p&gt;%1 presents a certificate Plumb has not seen before.&lt;/p&gt;&lt;p&gt;SHA-256:&lt;br&gt;&lt;tt&gt;%2&lt;/tt&gt;&lt;/p&gt;&lt;p&gt;Compare it with the fingerprint the headset shows (Device Portal, Security). Trust it and remember it?&lt;/p&gt;</source>
        <translation>&lt;p&gt;%1 zeigt ein Zertifikat, das Plumb noch nicht kennt.&lt;/p&gt;&lt;p&gt;SHA-256:&lt;br&gt;&lt;tt&gt;%2&lt;/tt&gt;&lt;/p&gt;&lt;p&gt;Vergleichen Sie es mit dem Fingerabdruck, den das Headset zeigt (Device Portal, Sicherheit). Vertrauen und merken?&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Update the topics</source>
        <translation>Themen aktualisieren</translation>
    </message>
    <message>
        <source>Plumb adds this review to the topics of %1: the figures of findings still there, &apos;verified&apos; on elements now within tolerance, new topics for new findings. The result is a new file; %1 stays as it is.</source>
        <translation>Plumb ergänzt die Themen von %1 um diese Prüfung: die Werte der noch bestehenden Befunde, „verified“ bei Bauteilen, die jetzt in der Toleranz liegen, neue Themen für neue Befunde. Das Ergebnis ist eine neue Datei; %1 bleibt unverändert.</translation>
    </message>
    <message>
        <source>As the archive</source>
        <translation>Wie das Archiv</translation>
    </message>
    <message>
        <source>BCF 2.1</source>
        <translation>BCF 2.1</translation>
    </message>
    <message>
        <source>BCF 3.0</source>
        <translation>BCF 3.0</translation>
    </message>
    <message>
        <source>Close the topics verified within tolerance</source>
        <translation>In der Toleranz bestätigte Themen schließen</translation>
    </message>
    <message>
        <source>With the closed status the archive&apos;s extensions name. Left unticked, the coordinator decides in the tracker.</source>
        <translation>Mit dem Abschlussstatus, den die Erweiterungen des Archivs nennen. Ohne Haken entscheidet die Koordination im Tracker.</translation>
    </message>
    <message>
        <source>Version</source>
        <translation>Version</translation>
    </message>
</context>
<context>
    <name>plumb::ErrorText</name>
    <message>
        <source>Cannot open &apos;%1&apos;: %2.</source>
        <translation>&apos;%1&apos; lässt sich nicht öffnen: %2.</translation>
    </message>
    <message>
        <source>Cannot read &apos;%1&apos;: %2.</source>
        <translation>&apos;%1&apos; lässt sich nicht lesen: %2.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is incomplete: %2. Copy or download it again.</source>
        <translation>&apos;%1&apos; ist unvollständig: %2. Kopieren oder laden Sie die Datei erneut.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is damaged: %2. Copy or download it again.</source>
        <translation>&apos;%1&apos; ist beschädigt: %2. Kopieren oder laden Sie die Datei erneut.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; was written by a newer Plumb: %2.</source>
        <translation>&apos;%1&apos; wurde von einer neueren Plumb-Version geschrieben: %2.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a format Plumb reads: %2.</source>
        <translation>&apos;%1&apos; ist kein Format, das Plumb liest: %2.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; does not look like a building: %2. A pack needs rooms enclosed by walls, floors and ceilings.</source>
        <translation>&apos;%1&apos; sieht nicht wie ein Gebäude aus: %2. Ein Paket braucht Räume, die von Wänden, Böden und Decken umschlossen sind.</translation>
    </message>
    <message>
        <source>Invalid setting: %2.</source>
        <translation>Ungültige Einstellung: %2.</translation>
    </message>
    <message>
        <source>Cannot write &apos;%1&apos;: %2.</source>
        <translation>&apos;%1&apos; lässt sich nicht schreiben: %2.</translation>
    </message>
    <message>
        <source>Cannot process &apos;%1&apos;: %2.</source>
        <translation>&apos;%1&apos; lässt sich nicht verarbeiten: %2.</translation>
    </message>
    <message>
        <source>Cancelled; nothing was written.</source>
        <translation>Abgebrochen; nichts wurde geschrieben.</translation>
    </message>
    <message>
        <source>the input</source>
        <translation>die Eingabe</translation>
    </message>
</context>
<context>
    <name>plumb::studio::DeviationHistogram</name>
    <message>
        <source>Signed deviation of the captured points on elements, -50 to +50 mm; points with no element (clutter) are not counted</source>
        <translation>Vorzeichenbehaftete Abweichung der erfassten Punkte auf Bauteilen, -50 bis +50 mm; Punkte ohne Bauteil (Störobjekte) werden nicht gezählt</translation>
    </message>
    <message>
        <source>%1 points on elements, %2 beyond the scale, %3 with no element</source>
        <translation>%1 Punkte auf Bauteilen, %2 außerhalb der Skala, %3 ohne Bauteil</translation>
    </message>
</context>
<context>
    <name>plumb::studio::DeviceWork</name>
    <message>
        <source>Pull the session into</source>
        <translation>Sitzung holen nach</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>Geräte</translation>
    </message>
    <message>
        <source>Connecting to %1</source>
        <translation>Verbinde mit %1</translation>
    </message>
    <message>
        <source>%1 added: the Plumb app is %2.</source>
        <translation>%1 hinzugefügt: Die Plumb-App ist %2.</translation>
    </message>
    <message>
        <source>Listing the sessions on %1</source>
        <translation>Liste die Sitzungen auf %1</translation>
    </message>
    <message>
        <source>Connected to %1: %2 sessions.</source>
        <translation>Mit %1 verbunden: %2 Sitzungen.</translation>
    </message>
    <message>
        <source>Pushing %1 to %2</source>
        <translation>Sende %1 an %2</translation>
    </message>
    <message>
        <source>%1 is active on %2 (SHA-256 %3).</source>
        <translation>%1 ist auf %2 aktiv (SHA-256 %3).</translation>
    </message>
    <message>
        <source>Pulling %1</source>
        <translation>Hole %1</translation>
    </message>
    <message>
        <source>%1 pulled into %2: %3 files, verified.</source>
        <translation>%1 nach %2 geholt: %3 Dateien, geprüft.</translation>
    </message>
    <message>
        <source>Delete a session</source>
        <translation>Sitzung löschen</translation>
    </message>
    <message>
        <source>Delete %1 from %2? This cannot be undone.</source>
        <translation>%1 von %2 löschen? Das lässt sich nicht rückgängig machen.</translation>
    </message>
    <message>
        <source>Deleting %1</source>
        <translation>Lösche %1</translation>
    </message>
</context>
<context>
    <name>plumb::studio::DevicesPanel</name>
    <message>
        <source>No headset yet: add one.</source>
        <translation>Noch kein Headset: Fügen Sie eines hinzu.</translation>
    </message>
    <message>
        <source>Add...</source>
        <translation>Hinzufügen...</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <source>Push pack</source>
        <translation>Paket senden</translation>
    </message>
    <message>
        <source>Pull...</source>
        <translation>Holen...</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Sitzung</translation>
    </message>
    <message>
        <source>Size (MB)</source>
        <translation>Größe (MB)</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Zustand</translation>
    </message>
    <message>
        <source>Add a headset by its Device Portal address</source>
        <translation>Ein Headset über seine Device-Portal-Adresse hinzufügen</translation>
    </message>
    <message>
        <source>Connect and list the sessions recorded on the headset</source>
        <translation>Verbinden und die auf dem Headset aufgezeichneten Sitzungen auflisten</translation>
    </message>
    <message>
        <source>Send the current pack and wait until the headset activates it</source>
        <translation>Das aktuelle Paket senden und warten, bis das Headset es aktiviert</translation>
    </message>
    <message>
        <source>Copy the selected session here, verified file by file</source>
        <translation>Die gewählte Sitzung hierher kopieren, Datei für Datei geprüft</translation>
    </message>
    <message>
        <source>Delete the selected session from the headset</source>
        <translation>Die gewählte Sitzung vom Headset löschen</translation>
    </message>
    <message>
        <source>finished</source>
        <translation>fertig</translation>
    </message>
    <message>
        <source>recording</source>
        <translation>wird aufgezeichnet</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Raum</translation>
    </message>
    <message>
        <source>Registration</source>
        <translation>Registrierung</translation>
    </message>
    <message>
        <source>Fitness</source>
        <translation>Übereinstimmung</translation>
    </message>
    <message>
        <source>Started %1</source>
        <translation>Begonnen %1</translation>
    </message>
</context>
<context>
    <name>plumb::studio::MainWindow</name>
    <message>
        <source>Open a model to start (File &gt; Open Model).</source>
        <translation>Öffnen Sie ein Modell, um zu beginnen (Datei &gt; Modell öffnen).</translation>
    </message>
    <message>
        <source>Plumb Studio</source>
        <translation>Plumb Studio</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <source>Pack</source>
        <translation>Paket</translation>
    </message>
    <message>
        <source>Review</source>
        <translation>Prüfung</translation>
    </message>
    <message>
        <source>Save pack as</source>
        <translation>Paket speichern unter</translation>
    </message>
    <message>
        <source>Plumb packs (*.plumbpack)</source>
        <translation>Plumb-Pakete (*.plumbpack)</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>Open &amp;Model...</source>
        <translation>&amp;Modell öffnen...</translation>
    </message>
    <message>
        <source>Open a building model</source>
        <translation>Gebäudemodell öffnen</translation>
    </message>
    <message>
        <source>Building models (*.ifc *.glb *.gltf *.fbx *.obj *.dae *.world);;All files (*)</source>
        <translation>Gebäudemodelle (*.ifc *.glb *.gltf *.fbx *.obj *.dae *.world);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Open &amp;Pack...</source>
        <translation>&amp;Paket öffnen...</translation>
    </message>
    <message>
        <source>Open a pack</source>
        <translation>Paket öffnen</translation>
    </message>
    <message>
        <source>Open &amp;Session...</source>
        <translation>&amp;Sitzung öffnen...</translation>
    </message>
    <message>
        <source>Open a recorded session</source>
        <translation>Aufgezeichnete Sitzung öffnen</translation>
    </message>
    <message>
        <source>&amp;Export Report...</source>
        <translation>Bericht &amp;exportieren...</translation>
    </message>
    <message>
        <source>Export the review</source>
        <translation>Prüfung exportieren</translation>
    </message>
    <message>
        <source>PDF report (*.pdf);;Element table (*.csv);;BCF 2.1 (*.bcf);;BCF 3.0 (*.bcfzip);;Deviation points (*.ply)</source>
        <translation>PDF-Bericht (*.pdf);;Bauteiltabelle (*.csv);;BCF 2.1 (*.bcf);;BCF 3.0 (*.bcfzip);;Abweichungspunkte (*.ply)</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;Find Element</source>
        <translation>Bauteil &amp;suchen</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Reset Camera</source>
        <translation>Kamera &amp;zurücksetzen</translation>
    </message>
    <message>
        <source>&amp;Hide Points</source>
        <translation>Punkte &amp;ausblenden</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Werkzeuge</translation>
    </message>
    <message>
        <source>&amp;Build Pack...</source>
        <translation>Paket &amp;erstellen...</translation>
    </message>
    <message>
        <source>&amp;Cancel Task</source>
        <translation>Aufgabe &amp;abbrechen</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About Plumb Studio</source>
        <translation>Ü&amp;ber Plumb Studio</translation>
    </message>
    <message>
        <source>About Plumb Studio</source>
        <translation>Über Plumb Studio</translation>
    </message>
    <message>
        <source>Opening %1</source>
        <translation>Öffne %1</translation>
    </message>
    <message>
        <source>%1: %2 elements, %3 triangles.</source>
        <translation>%1: %2 Bauteile, %3 Dreiecke.</translation>
    </message>
    <message>
        <source>Reading the pack %1</source>
        <translation>Lese das Paket %1</translation>
    </message>
    <message>
        <source>%1: %2 workspaces, verified (SHA-256 %3).</source>
        <translation>%1: %2 Arbeitsbereiche, geprüft (SHA-256 %3).</translation>
    </message>
    <message>
        <source>Invalid parameter</source>
        <translation>Ungültiger Parameter</translation>
    </message>
    <message>
        <source>Building the pack</source>
        <translation>Erstelle das Paket</translation>
    </message>
    <message>
        <source>%1 workspaces; points base %2, fine %3, coarse %4; %5 MB, built in %6 s.</source>
        <translation>%1 Arbeitsbereiche; Punkte Basis %2, fein %3, grob %4; %5 MB, erstellt in %6 s.</translation>
    </message>
    <message>
        <source>Pack written to %1.</source>
        <translation>Paket nach %1 geschrieben.</translation>
    </message>
    <message>
        <source>Demo</source>
        <translation>Demo</translation>
    </message>
    <message>
        <source>The sample site is not in %1 yet. Run &apos;plumb demo -o %1&apos; first (it generates the site, its pack and a recorded session).</source>
        <translation>Die Beispielbaustelle liegt noch nicht in %1. Führen Sie zuerst &apos;plumb demo -o %1&apos; aus (es erzeugt die Baustelle, ihr Paket und eine aufgezeichnete Sitzung).</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>Geräte</translation>
    </message>
    <message>
        <source>Open P&amp;roject...</source>
        <translation>P&amp;rojekt öffnen...</translation>
    </message>
    <message>
        <source>Open a project</source>
        <translation>Projekt öffnen</translation>
    </message>
    <message>
        <source>Plumb projects (*.plumbsite)</source>
        <translation>Plumb-Projekte (*.plumbsite)</translation>
    </message>
    <message>
        <source>Recent Projects</source>
        <translation>Zuletzt geöffnete Projekte</translation>
    </message>
    <message>
        <source>&amp;Save Project</source>
        <translation>Projekt &amp;speichern</translation>
    </message>
    <message>
        <source>Save the project as</source>
        <translation>Projekt speichern unter</translation>
    </message>
    <message>
        <source>Save Project &amp;As...</source>
        <translation>Projekt speichern &amp;unter...</translation>
    </message>
    <message>
        <source>The model has changed</source>
        <translation>Das Modell hat sich geändert</translation>
    </message>
    <message>
        <source>%1 is not the file the project was saved with (its SHA-256 differs). Build the pack again before pushing it.</source>
        <translation>%1 ist nicht die Datei, mit der das Projekt gespeichert wurde (ihr SHA-256 weicht ab). Erstellen Sie das Paket neu, bevor Sie es senden.</translation>
    </message>
    <message>
        <source>Save the project</source>
        <translation>Projekt speichern</translation>
    </message>
    <message>
        <source>Project saved to %1.</source>
        <translation>Projekt in %1 gespeichert.</translation>
    </message>
    <message>
        <source>Distance: %1 m</source>
        <translation>Abstand: %1 m</translation>
    </message>
    <message>
        <source>&amp;Section</source>
        <translation>&amp;Schnitt</translation>
    </message>
    <message>
        <source>Cut the model away above the section height</source>
        <translation>Das Modell oberhalb der Schnitthöhe wegschneiden</translation>
    </message>
    <message>
        <source>View</source>
        <translation>Ansicht</translation>
    </message>
    <message>
        <source>Section height (model frame)</source>
        <translation>Schnitthöhe (Modellsystem)</translation>
    </message>
    <message>
        <source>&amp;Measure</source>
        <translation>&amp;Messen</translation>
    </message>
    <message>
        <source>Measure: click two points on the model.</source>
        <translation>Messen: Klicken Sie zwei Punkte am Modell an.</translation>
    </message>
    <message>
        <source>Measure the distance between two points on the model (M)</source>
        <translation>Den Abstand zweier Punkte am Modell messen (M)</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <source>Section &amp;Box Around Selection</source>
        <translation>Schnitt&amp;box um die Auswahl</translation>
    </message>
    <message>
        <source>Select an element or a workspace first.</source>
        <translation>Wählen Sie zuerst ein Element oder einen Arbeitsbereich.</translation>
    </message>
    <message>
        <source>Keep only what lies within a box around the selected element, or else the selected workspace, with a margin (B)</source>
        <translation>Nur zeigen, was in einer Box um das gewählte Element, sonst um den gewählten Arbeitsbereich liegt, mit Rand (B)</translation>
    </message>
    <message>
        <source>Plumb Studio speaks the new language from its next start.</source>
        <translation>Plumb Studio verwendet die neue Sprache ab dem nächsten Start.</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Plumb Studio %1&lt;/h3&gt;&lt;p&gt;Prepares construction sites for mixed reality and reviews what a HoloLens 2 recorded against the building model.&lt;/p&gt;&lt;p&gt;Built with %2.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Plumb Studio %1&lt;/h3&gt;&lt;p&gt;Bereitet Baustellen für Mixed Reality vor und prüft, was eine HoloLens 2 aufgezeichnet hat, gegen das Gebäudemodell.&lt;/p&gt;&lt;p&gt;Erstellt mit %2.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Printed side of the next marker placed (0.10 to 0.25 m recommended; at least 0.05 m)</source>
        <translation>Gedruckte Seitenlänge des nächsten Markers (0,10 bis 0,25 m empfohlen; mindestens 0,05 m)</translation>
    </message>
    <message>
        <source>Place &amp;Marker</source>
        <translation>&amp;Marker platzieren</translation>
    </message>
    <message>
        <source>Place a marker: click the wall (or floor) it goes on.</source>
        <translation>Marker platzieren: klicken Sie auf die Wand (oder den Boden), an die er kommt.</translation>
    </message>
    <message>
        <source>Place a QR marker where you click on the model; it takes the surface&apos;s orientation and goes into the pack (Q)</source>
        <translation>Einen QR-Marker dort platzieren, wo Sie auf das Modell klicken; er übernimmt die Ausrichtung der Fläche und kommt ins Paket (Q)</translation>
    </message>
    <message>
        <source>Export Marker &amp;Sheet...</source>
        <translation>Marker&amp;blatt exportieren...</translation>
    </message>
    <message>
        <source>Save the marker sheet as</source>
        <translation>Markerblatt speichern unter</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>The pack&apos;s QR codes at their true printed size, one per page, with where each one goes</source>
        <translation>Die QR-Codes des Pakets in echter Druckgröße, einer pro Seite, mit dem Ort, an den jeder gehört</translation>
    </message>
    <message>
        <source>Topics</source>
        <translation>Themen</translation>
    </message>
    <message>
        <source>Open &amp;Topics (BCF)...</source>
        <translation>&amp;Themen öffnen (BCF)...</translation>
    </message>
    <message>
        <source>Open the site&apos;s topics</source>
        <translation>Die Themen der Baustelle öffnen</translation>
    </message>
    <message>
        <source>BCF archives (*.bcf *.bcfzip)</source>
        <translation>BCF-Archive (*.bcf *.bcfzip)</translation>
    </message>
    <message>
        <source>&amp;Update Topics from Review...</source>
        <translation>Themen aus der Prüfung &amp;aktualisieren...</translation>
    </message>
    <message>
        <source>The coordinator&apos;s topics</source>
        <translation>Die Themen der Koordination</translation>
    </message>
    <message>
        <source>Write the updated topics to</source>
        <translation>Aktualisierte Themen schreiben nach</translation>
    </message>
</context>
<context>
    <name>plumb::studio::ModelTreePanel</name>
    <message>
        <source>Search elements (name, type, GlobalId)</source>
        <translation>Bauteile suchen (Name, Typ, GlobalId)</translation>
    </message>
    <message>
        <source>Element</source>
        <translation>Bauteil</translation>
    </message>
    <message>
        <source>GlobalId</source>
        <translation>GlobalId</translation>
    </message>
    <message>
        <source>(no storey)</source>
        <translation>(kein Geschoss)</translation>
    </message>
    <message>
        <source>(no type)</source>
        <translation>(kein Typ)</translation>
    </message>
    <message>
        <source>(unnamed)</source>
        <translation>(ohne Namen)</translation>
    </message>
</context>
<context>
    <name>plumb::studio::PackPanel</name>
    <message>
        <source>Build pack...</source>
        <translation>Paket erstellen...</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Prepare the pack with these parameters (Ctrl+B)</source>
        <translation>Das Paket mit diesen Parametern vorbereiten (Strg+B)</translation>
    </message>
    <message>
        <source>Base level</source>
        <translation>Basisebene</translation>
    </message>
    <message>
        <source>Fine level</source>
        <translation>Feine Ebene</translation>
    </message>
    <message>
        <source>Coarse level</source>
        <translation>Grobe Ebene</translation>
    </message>
    <message>
        <source>Base level by element</source>
        <translation>Basisebene nach Bauteil</translation>
    </message>
    <message>
        <source>Which inner-shell points to preview, and how to colour them</source>
        <translation>Welche Punkte der Innenhülle gezeigt und wie sie eingefärbt werden</translation>
    </message>
    <message>
        <source>Click a workspace to preview its inner shell</source>
        <translation>Klicken Sie auf einen Arbeitsbereich, um seine Innenhülle zu sehen</translation>
    </message>
    <message>
        <source>Write pack with edits</source>
        <translation>Paket mit Änderungen schreiben</translation>
    </message>
    <message>
        <source>Merge</source>
        <translation>Zusammenführen</translation>
    </message>
    <message>
        <source>Split</source>
        <translation>Teilen</translation>
    </message>
    <message>
        <source>Preview workspaces</source>
        <translation>Arbeitsbereiche vorschauen</translation>
    </message>
    <message>
        <source>Live</source>
        <translation>Live</translation>
    </message>
    <message>
        <source>Show the grid cells kept, the probes, the sight lines between them and the workspaces they form, without casting the shells</source>
        <translation>Die behaltenen Rasterzellen, die Sonden, die Sichtlinien zwischen ihnen und die daraus gebildeten Arbeitsbereiche zeigen, ohne die Hüllen zu berechnen</translation>
    </message>
    <message>
        <source>Preview again whenever a parameter changes (only the stages it affects are recomputed)</source>
        <translation>Bei jeder Parameteränderung neu vorschauen (nur die betroffenen Stufen werden neu berechnet)</translation>
    </message>
    <message>
        <source>Merge the two selected workspaces into one (a room the grouping cut in two); only the merged workspace is rebuilt</source>
        <translation>Die zwei gewählten Arbeitsbereiche zu einem zusammenführen (ein Raum, den die Gruppierung geteilt hat); nur der zusammengeführte wird neu erstellt</translation>
    </message>
    <message>
        <source>Split the selected workspace in two (two rooms the grouping joined), by its own sight lines; only its halves are rebuilt</source>
        <translation>Den gewählten Arbeitsbereich in zwei teilen (zwei Räume, die die Gruppierung verbunden hat), nach seinen eigenen Sichtlinien; nur seine Hälften werden neu erstellt</translation>
    </message>
    <message>
        <source>Open the model the pack was prepared from to merge or split</source>
        <translation>Öffnen Sie das Modell, aus dem das Paket erstellt wurde, um zusammenzuführen oder zu teilen</translation>
    </message>
    <message>
        <source>Rewrite the pack with the edited workspaces: renamed, left out, merged or split</source>
        <translation>Das Paket mit den geänderten Arbeitsbereichen neu schreiben: umbenannt, ausgelassen, zusammengeführt oder geteilt</translation>
    </message>
</context>
<context>
    <name>plumb::studio::ReviewPanel</name>
    <message>
        <source>Open a session to review it (File &gt; Open Session).</source>
        <translation>Öffnen Sie eine Sitzung, um sie zu prüfen (Datei &gt; Sitzung öffnen).</translation>
    </message>
    <message>
        <source>DIN 18202 (structure)</source>
        <translation>DIN 18202 (Rohbau)</translation>
    </message>
    <message>
        <source>DIN 18202 (finished surfaces)</source>
        <translation>DIN 18202 (fertige Oberflächen)</translation>
    </message>
    <message>
        <source>DIN 18202 (high requirements)</source>
        <translation>DIN 18202 (erhöhte Anforderungen)</translation>
    </message>
    <message>
        <source>Tolerance preset for the next review</source>
        <translation>Toleranzvorgabe für die nächste Prüfung</translation>
    </message>
    <message>
        <source>Tolerances</source>
        <translation>Toleranzen</translation>
    </message>
    <message>
        <source>Element</source>
        <translation>Bauteil</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>Typ</translation>
    </message>
    <message>
        <source>Storey</source>
        <translation>Geschoss</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Median |d| (mm)</source>
        <translation>Median |d| (mm)</translation>
    </message>
    <message>
        <source>p95 |d| (mm)</source>
        <translation>p95 |d| (mm)</translation>
    </message>
    <message>
        <source>Displacement (mm)</source>
        <translation>Versatz (mm)</translation>
    </message>
    <message>
        <source>Observed (%)</source>
        <translation>Erfasst (%)</translation>
    </message>
    <message>
        <source>Frame</source>
        <translation>Bild</translation>
    </message>
    <message>
        <source>Scrub through the recording: the headset&apos;s frustum and what it saw</source>
        <translation>Durch die Aufzeichnung blättern: der Sichtkegel des Headsets und was es sah</translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation>%1 von %2</translation>
    </message>
    <message>
        <source>Apply nudge</source>
        <translation>Korrektur anwenden</translation>
    </message>
    <message>
        <source>Re-register</source>
        <translation>Neu registrieren</translation>
    </message>
    <message>
        <source>Nudge step: metres along x, y, z; tenths of a degree per centimetre for yaw</source>
        <translation>Korrekturschritt: Meter in x, y, z; Zehntelgrad je Zentimeter für die Drehung</translation>
    </message>
    <message>
        <source>Review again with the nudged pose; it is recorded in the session&apos;s log</source>
        <translation>Erneut mit der korrigierten Pose prüfen; sie wird im Sitzungsprotokoll vermerkt</translation>
    </message>
    <message>
        <source>Register the session again with the engine, from scratch</source>
        <translation>Die Sitzung mit der Engine neu registrieren, von vorn</translation>
    </message>
    <message>
        <source>Pose</source>
        <translation>Pose</translation>
    </message>
    <message>
        <source>as registered</source>
        <translation>wie registriert</translation>
    </message>
    <message>
        <source>%1, %2, %3 mm; yaw %4 deg</source>
        <translation>%1, %2, %3 mm; Drehung %4°</translation>
    </message>
    <message>
        <source>How well the scan lies on the workspace at the nudged pose, measured as the registration measures it</source>
        <translation>Wie gut der Scan in der verschobenen Pose auf dem Arbeitsbereich liegt, gemessen wie bei der Registrierung</translation>
    </message>
    <message>
        <source>Align by hand...</source>
        <translation>Von Hand ausrichten...</translation>
    </message>
    <message>
        <source>6 DoF</source>
        <translation>6 FG</translation>
    </message>
    <message>
        <source>Also tilt the pose (pitch and roll); usually only the turn about the vertical is needed</source>
        <translation>Die Pose auch neigen (Nicken und Rollen); meist genügt die Drehung um die Senkrechte</translation>
    </message>
    <message>
        <source>When the engine cannot register the session: set the scan level in the room selected in the Pack dock, then nudge it into place with the live fitness as a guide</source>
        <translation>Wenn die Engine die Sitzung nicht registrieren kann: den Scan waagerecht in den im Paket-Fenster gewählten Raum setzen und ihn dann mit der Live-Passung als Hilfe zurechtschieben</translation>
    </message>
    <message>
        <source>; pitch %1, roll %2 deg</source>
        <translation>; Nicken %1, Rollen %2 Grad</translation>
    </message>
    <message>
        <source>Live fit</source>
        <translation>Passung live</translation>
    </message>
</context>
<context>
    <name>plumb::studio::ReviewWork</name>
    <message>
        <source>Align by hand</source>
        <translation>Von Hand ausrichten</translation>
    </message>
    <message>
        <source>Select the room the session was recorded in, in the Pack dock&apos;s list of workspaces, then try again.</source>
        <translation>Wählen Sie den Raum, in dem die Sitzung aufgezeichnet wurde, in der Liste der Arbeitsbereiche im Paket-Fenster, und versuchen Sie es erneut.</translation>
    </message>
    <message>
        <source>fitness %1, RMSE %2 mm (reviewed pose: %3, %4 mm)</source>
        <translation>Fitness %1, RMSE %2 mm (geprüfte Pose: %3, %4 mm)</translation>
    </message>
    <message>
        <source>Open a session</source>
        <translation>Sitzung öffnen</translation>
    </message>
    <message>
        <source>A review needs the model and its pack: open or build the pack first.</source>
        <translation>Eine Prüfung braucht das Modell und sein Paket: Öffnen oder erstellen Sie zuerst das Paket.</translation>
    </message>
    <message>
        <source>Tolerances</source>
        <translation>Toleranzen</translation>
    </message>
    <message>
        <source>Reviewing %1</source>
        <translation>Prüfe %1</translation>
    </message>
    <message>
        <source>Session %1 reviewed: %2 elements in view.</source>
        <translation>Sitzung %1 geprüft: %2 Bauteile im Blick.</translation>
    </message>
    <message>
        <source>Aligned by hand in %1 (engine: fitness %2, RMSE %3 mm, margin %4); uncertainty %5 mm.</source>
        <translation>Von Hand ausgerichtet in %1 (Engine: Übereinstimmung %2, RMSE %3 mm, Abstand %4); Unsicherheit %5 mm.</translation>
    </message>
    <message>
        <source>Placed by QR markers in %1: fitness %2, RMSE %3 mm, margin %4; uncertainty %5 mm.</source>
        <translation>Mit QR-Markern platziert in %1: Übereinstimmung %2, RMSE %3 mm, Abstand %4; Unsicherheit %5 mm.</translation>
    </message>
    <message>
        <source>Registered in %1 from QR markers refined on the geometry: fitness %2, RMSE %3 mm, margin %4; uncertainty %5 mm.</source>
        <translation>Registriert in %1 aus QR-Markern, an der Geometrie verfeinert: Übereinstimmung %2, RMSE %3 mm, Abstand %4; Unsicherheit %5 mm.</translation>
    </message>
    <message>
        <source>Registered in %1: fitness %2, RMSE %3 mm, margin to the runner-up %4; uncertainty %5 mm.</source>
        <translation>Registriert in %1: Übereinstimmung %2, RMSE %3 mm, Abstand zum Zweitbesten %4; Unsicherheit %5 mm.</translation>
    </message>
    <message>
        <source>Open the session first (File &gt; Open Session).</source>
        <translation>Öffnen Sie zuerst die Sitzung (Datei &gt; Sitzung öffnen).</translation>
    </message>
    <message>
        <source>Exporting %1</source>
        <translation>Exportiere %1</translation>
    </message>
    <message>
        <source>Exported %1.</source>
        <translation>%1 exportiert.</translation>
    </message>
    <message>
        <source>Open topics</source>
        <translation>Themen öffnen</translation>
    </message>
    <message>
        <source>Open the site&apos;s model first: topics are shown on its elements.</source>
        <translation>Öffnen Sie zuerst das Modell der Baustelle: Themen werden an seinen Elementen gezeigt.</translation>
    </message>
    <message>
        <source>Topics of %1: %2.</source>
        <translation>Themen von %1: %2.</translation>
    </message>
    <message>
        <source>Update the topics</source>
        <translation>Themen aktualisieren</translation>
    </message>
    <message>
        <source>Review a session first: its findings update the topics.</source>
        <translation>Prüfen Sie zuerst eine Sitzung: Ihre Befunde aktualisieren die Themen.</translation>
    </message>
    <message>
        <source>Updating the topics of %1</source>
        <translation>Themen von %1 werden aktualisiert</translation>
    </message>
    <message>
        <source>Topics updated in %1: %2 verified, %3 still out, %4 new, %5 closed.</source>
        <translation>Themen in %1 aktualisiert: %2 bestätigt, %3 weiterhin abweichend, %4 neu, %5 geschlossen.</translation>
    </message>
</context>
<context>
    <name>plumb::studio::SceneView</name>
    <message>
        <source>Deviation (mm)</source>
        <translation>Abweichung (mm)</translation>
    </message>
</context>
<context>
    <name>plumb::studio::TaskRunner</name>
    <message>
        <source>Busy</source>
        <translation>Beschäftigt</translation>
    </message>
    <message>
        <source>Wait for %1 to finish, or cancel it (Esc).</source>
        <translation>Warten Sie, bis %1 fertig ist, oder brechen Sie ab (Esc).</translation>
    </message>
    <message>
        <source>%1: cancelled, nothing was written.</source>
        <translation>%1: abgebrochen, nichts wurde geschrieben.</translation>
    </message>
    <message>
        <source>%1 failed.</source>
        <translation>%1 ist fehlgeschlagen.</translation>
    </message>
    <message>
        <source>%1 failed</source>
        <translation>%1 fehlgeschlagen</translation>
    </message>
    <message>
        <source>%1: done.</source>
        <translation>%1: fertig.</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
</context>
<context>
    <name>plumb::studio::TopicsPanel</name>
    <message>
        <source>Open a BCF archive of the site (File &gt; Open Topics).</source>
        <translation>Öffnen Sie ein BCF-Archiv der Baustelle (Datei &gt; Themen öffnen).</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Title</source>
        <translation>Titel</translation>
    </message>
    <message>
        <source>Element</source>
        <translation>Element</translation>
    </message>
    <message>
        <source>Room</source>
        <translation>Raum</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Datum</translation>
    </message>
    <message>
        <source>Comments</source>
        <translation>Kommentare</translation>
    </message>
    <message>
        <source>Topics in %1: %2</source>
        <translation>Themen in %1: %2</translation>
    </message>
    <message>
        <source>Assigned to</source>
        <translation>Zugewiesen an</translation>
    </message>
    <message>
        <source>Topics in %1: %2 (%3 notes on the update; hover for them)</source>
        <translation>Themen in %1: %2 (%3 Hinweise zur Aktualisierung; darauf zeigen, um sie zu lesen)</translation>
    </message>
</context>
<context>
    <name>plumb::studio::WorkspaceWork</name>
    <message>
        <source>Rename workspace to %1</source>
        <translation>Arbeitsbereich in %1 umbenennen</translation>
    </message>
    <message>
        <source>Include workspace</source>
        <translation>Arbeitsbereich aufnehmen</translation>
    </message>
    <message>
        <source>Leave out workspace</source>
        <translation>Arbeitsbereich weglassen</translation>
    </message>
    <message>
        <source>Invalid parameter</source>
        <translation>Ungültiger Parameter</translation>
    </message>
    <message>
        <source>Previewing the workspaces</source>
        <translation>Vorschau der Arbeitsbereiche</translation>
    </message>
    <message>
        <source>Preview: %1 cells kept, %2 of %3 probes in %4 workspaces, %5 of %6 sight lines visible (%7).</source>
        <translation>Vorschau: %1 Zellen behalten, %2 von %3 Sonden in %4 Arbeitsbereichen, %5 von %6 Sichtlinien frei (%7).</translation>
    </message>
    <message>
        <source>probes and sight lines reused</source>
        <translation>Sonden und Sichtlinien wiederverwendet</translation>
    </message>
    <message>
        <source>probes reused, sight lines tested again</source>
        <translation>Sonden wiederverwendet, Sichtlinien neu geprüft</translation>
    </message>
    <message>
        <source>all computed</source>
        <translation>alles berechnet</translation>
    </message>
    <message>
        <source>Place a marker</source>
        <translation>Marker platzieren</translation>
    </message>
    <message>
        <source>%1

Click a flat part of a wall or floor that the pack&apos;s rooms see, away from corners and openings.</source>
        <translation>%1

Klicken Sie auf einen ebenen Teil einer Wand oder des Bodens, den die Räume des Pakets sehen, abseits von Ecken und Öffnungen.</translation>
    </message>
    <message>
        <source>Place marker %1</source>
        <translation>Marker %1 platzieren</translation>
    </message>
    <message>
        <source>Marker %1 placed on %2.</source>
        <translation>Marker %1 auf %2 platziert.</translation>
    </message>
    <message>
        <source>Writing the marker sheet %1</source>
        <translation>Markerblatt %1 wird geschrieben</translation>
    </message>
    <message>
        <source>Marker sheet written to %1.</source>
        <translation>Markerblatt nach %1 geschrieben.</translation>
    </message>
    <message>
        <source>Workspaces</source>
        <translation>Arbeitsbereiche</translation>
    </message>
    <message>
        <source>Merge workspaces %1 and %2</source>
        <translation>Arbeitsbereiche %1 und %2 zusammenführen</translation>
    </message>
    <message>
        <source>Split workspace %1</source>
        <translation>Arbeitsbereich %1 teilen</translation>
    </message>
    <message>
        <source>%1: %2 workspaces; %3 rebuilt, %4 shell rays cast anew for %5 probes (%6 probes reused).</source>
        <translation>%1: %2 Arbeitsbereiche; %3 neu erstellt, %4 Hüllstrahlen neu für %5 Sonden geworfen (%6 Sonden wiederverwendet).</translation>
    </message>
    <message>
        <source>Edits of the project</source>
        <translation>Änderungen des Projekts</translation>
    </message>
    <message>
        <source>The project merges or splits workspaces, which needs the model the pack was prepared from. Open that model, then the project again.</source>
        <translation>Das Projekt führt Arbeitsbereiche zusammen oder teilt sie; dazu braucht es das Modell, aus dem das Paket erstellt wurde. Öffnen Sie dieses Modell und dann das Projekt erneut.</translation>
    </message>
    <message>
        <source>Applying the project&apos;s workspace edits</source>
        <translation>Arbeitsbereichsänderungen des Projekts werden angewendet</translation>
    </message>
    <message>
        <source>Writing the pack with the edits</source>
        <translation>Schreibe das Paket mit den Änderungen</translation>
    </message>
    <message>
        <source>%1 workspaces written to %2 (SHA-256 %3).</source>
        <translation>%1 Arbeitsbereiche nach %2 geschrieben (SHA-256 %3).</translation>
    </message>
    <message>
        <source>%1: %2 points at %3 cm.</source>
        <translation>%1: %2 Punkte bei %3 cm.</translation>
    </message>
</context>
</TS>
