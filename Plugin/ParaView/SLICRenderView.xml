<ServerManagerConfiguration>
  <ProxyGroup name="views">
    <SLICRenderViewProxy name="SLICRenderView"
                         class="vtkSLICRenderView"
                         label="SLIC Render View"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="views"
                         base_proxyname="RenderView">
      <Documentation short_help="A render view composited by SLIC instead of IceT.">
        ParaView's render view, whose parallel images are composited by Scheduled Linear Image
        Compositing (or one of the textbook algorithms beside it) instead of IceT. Volumes and
        translucent geometry are blended in visibility order, opaque geometry by depth.
      </Documentation>

      <IntVectorProperty name="CompositingAlgorithm"
                         command="SetCompositingAlgorithm"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="SLIC" />
          <Entry value="1" text="BinarySwap" />
          <Entry value="2" text="DirectSend" />
          <Entry value="3" text="RadixK" />
        </EnumerationDomain>
        <Hints>
          <PropertyLink group="settings" proxy="SLIC" property="CompositingAlgorithm" unlink_if_modified="1" />
        </Hints>
        <Documentation>
          The compositing strategy: SLIC (scheduled spans, the default), BinarySwap (folding for
          any rank count), DirectSend, or RadixK (rounds of at most RadixK ranks).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="AssignmentRule"
                         command="SetAssignmentRule"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Paper" />
          <Entry value="1" text="HostAware" />
        </EnumerationDomain>
        <Hints>
          <PropertyLink group="settings" proxy="SLIC" property="AssignmentRule" unlink_if_modified="1" />
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="CompositingAlgorithm" value="0" />
        </Hints>
        <Documentation>
          SLIC only: which rank blends each span that several ranks cover. HostAware (the
          default) lets the host blend the two-rank overlaps it covers, and blend its own piece
          behind the result of a larger one where it lies behind the others, which never sends
          more bytes into the host and often fewer in all; Paper is the rule of the SLIC paper.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="RadixK"
                         command="SetRadixK"
                         number_of_elements="1"
                         default_values="8"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="2" />
        <Hints>
          <PropertyLink group="settings" proxy="SLIC" property="RadixK" unlink_if_modified="1" />
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="CompositingAlgorithm" value="3" />
        </Hints>
        <Documentation>
          RadixK only: the largest round, at least 2 (default 8). The ranks are factored into
          rounds of at most k ranks each; a prime factor above k is a round of its own.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Compression"
                         command="SetCompression"
                         number_of_elements="1"
                         default_values="3"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Off" />
          <Entry value="1" text="LZ4" />
          <Entry value="2" text="Zstd" />
          <Entry value="3" text="Auto" />
        </EnumerationDomain>
        <Hints>
          <PropertyLink group="settings" proxy="SLIC" property="Compression" unlink_if_modified="1" />
        </Hints>
        <Documentation>
          Lossless compression of every message after packing: Off, LZ4, Zstd, or Auto (the
          default), which chooses per frame from the measured link and codec, alike on every
          rank: a codec on links slower than it, none on shared memory.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="MarginPixels"
                         command="SetMarginPixels"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" />
        <Hints>
          <PropertyLink group="settings" proxy="SLIC" property="MarginPixels" unlink_if_modified="1" />
        </Hints>
        <Documentation>
          Whole pixels by which each rank's footprint is dilated, at least 0 (default 1: VTK's
          GPU ray caster draws up to one pixel beyond a block's footprint): every pixel within
          that many pixels of the projected bounds is composited, so points and lines up to
          twice as wide are held (tubes reach further); wider ones make the frame fall back. Raise it for renderers
          that draw further past their bounds (FootprintCheck finds them).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ActivePixelEncoding"
                         command="SetActivePixelEncoding"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Hints>
          <PropertyLink group="settings" proxy="SLIC" property="ActivePixelEncoding" unlink_if_modified="1" />
        </Hints>
        <Documentation>
          Send only non-background pixels, run-length encoded. Off by default: with
          Compression Auto, dense spans were the faster on most links measured (a codec removes
          the background runs on slow links, and shared memory is faster dense). SLIC's dense
          spans leave out the background at their two ends.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="FootprintCheck"
                         command="SetFootprintCheck"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Hints>
          <PropertyLink group="settings" proxy="SLIC" property="FootprintCheck" unlink_if_modified="1" />
        </Hints>
        <Documentation>
          Count, every frame, the drawn pixels that lie outside their rank's footprint and so
          would not be composited (a full pass over each rank's image), and warn the first time.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="LastCompositeTime"
                            command="GetLastCompositeTime"
                            information_only="1"
                            panel_visibility="advanced">
        <SimpleDoubleInformationHelper />
        <Documentation>
          Seconds the last composited frame took on its slowest rank.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="LastScheduleTime"
                            command="GetLastScheduleTime"
                            information_only="1"
                            panel_visibility="advanced">
        <SimpleDoubleInformationHelper />
        <Documentation>
          Seconds the slowest rank of the last composited frame spent computing its schedule
          (footprints, spans, assignment); SLIC's phase, 0 for the other algorithms.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="LastExchangeTime"
                            command="GetLastExchangeTime"
                            information_only="1"
                            panel_visibility="advanced">
        <SimpleDoubleInformationHelper />
        <Documentation>
          Seconds the slowest rank of the last composited frame spent sending and receiving the
          pieces to blend, waits included.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="LastBlendTime"
                            command="GetLastBlendTime"
                            information_only="1"
                            panel_visibility="advanced">
        <SimpleDoubleInformationHelper />
        <Documentation>
          Seconds the slowest rank of the last composited frame spent blending.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="LastCollectTime"
                            command="GetLastCollectTime"
                            information_only="1"
                            panel_visibility="advanced">
        <SimpleDoubleInformationHelper />
        <Documentation>
          Seconds the slowest rank of the last composited frame spent sending results to the
          host and assembling the final image. The four phases add up to at most
          LastCompositeTime, which also holds the frame's agreement between the ranks.
        </Documentation>
      </DoubleVectorProperty>

      <IdTypeVectorProperty name="LastBytesSent"
                            command="GetLastBytesSent"
                            information_only="1"
                            panel_visibility="advanced">
        <SimpleIdTypeInformationHelper />
        <Documentation>
          Bytes all ranks sent to composite the last frame.
        </Documentation>
      </IdTypeVectorProperty>

      <IdTypeVectorProperty name="LastBytesIntoHost"
                            command="GetLastBytesIntoHost"
                            information_only="1"
                            panel_visibility="advanced">
        <SimpleIdTypeInformationHelper />
        <Documentation>
          Bytes that entered the host rank (rank 0) in the last composited frame.
        </Documentation>
      </IdTypeVectorProperty>

      <StringVectorProperty name="LastCompositingError"
                            command="GetLastCompositingError"
                            information_only="1"
                            panel_visibility="advanced">
        <SimpleStringInformationHelper />
        <Documentation>
          The last frame's compositing error, the same on every rank; empty after a success.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="LastFrameStatus"
                         command="GetLastFrameStatus"
                         information_only="1"
                         panel_visibility="advanced">
        <SimpleIntInformationHelper />
        <Documentation>
          How the last frame ended: 0 composited; 1 composited by the reference strategy because
          the chosen one could not (the image is right); 2 failed (the image is a magenta and
          black checkerboard, and LastCompositingError says why).
        </Documentation>
      </IntVectorProperty>

      <IdTypeVectorProperty name="FallbackCount"
                            command="GetFallbackCount"
                            information_only="1"
                            panel_visibility="advanced">
        <SimpleIdTypeInformationHelper />
        <Documentation>
          Frames this view composited by the reference strategy because the chosen one could not.
        </Documentation>
      </IdTypeVectorProperty>

      <IdTypeVectorProperty name="LastPixelsOutsideFootprint"
                            command="GetLastPixelsOutsideFootprint"
                            information_only="1"
                            panel_visibility="advanced">
        <SimpleIdTypeInformationHelper />
        <Documentation>
          With FootprintCheck on: drawn pixels of the last frame outside their rank's footprint.
        </Documentation>
      </IdTypeVectorProperty>

      <StringVectorProperty name="LastPropertyError"
                            command="GetLastPropertyError"
                            information_only="1"
                            panel_visibility="advanced">
        <SimpleStringInformationHelper />
        <Documentation>
          The last property value the server's view refused (a raw value outside the property's
          domain), the same on every rank; empty once that property is given a value it accepts.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="CompositingAlgorithmInfo"
                         command="GetCompositingAlgorithm"
                         information_only="1"
                         panel_visibility="never">
        <SimpleIntInformationHelper />
        <Documentation>
          The algorithm the server's view composites with, which a refused value leaves as it was.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ActivePixelEncodingInfo"
                         command="GetActivePixelEncoding"
                         information_only="1"
                         panel_visibility="never">
        <SimpleIntInformationHelper />
        <Documentation>
          Whether the server's view encodes active pixels.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="FootprintCheckInfo"
                         command="GetFootprintCheck"
                         information_only="1"
                         panel_visibility="never">
        <SimpleIntInformationHelper />
        <Documentation>
          Whether the server's view checks the footprints.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="AssignmentRuleInfo"
                         command="GetAssignmentRule"
                         information_only="1"
                         panel_visibility="never">
        <SimpleIntInformationHelper />
        <Documentation>
          The assignment rule the server's view holds, which a refused value leaves as it was.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="RadixKInfo"
                         command="GetRadixK"
                         information_only="1"
                         panel_visibility="never">
        <SimpleIntInformationHelper />
        <Documentation>
          The radix-k k the server's view holds.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="CompressionInfo"
                         command="GetCompression"
                         information_only="1"
                         panel_visibility="never">
        <SimpleIntInformationHelper />
        <Documentation>
          The compression the server's view holds.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="MarginPixelsInfo"
                         command="GetMarginPixels"
                         information_only="1"
                         panel_visibility="never">
        <SimpleIntInformationHelper />
        <Documentation>
          The footprint margin the server's view holds.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="CompositesInParallel"
                         command="GetCompositesInParallel"
                         information_only="1"
                            panel_visibility="advanced">
        <SimpleIntInformationHelper />
        <Documentation>
          1 where the server's ranks composite with SLIC, 0 on one rank.
        </Documentation>
      </IntVectorProperty>
    </SLICRenderViewProxy>
  </ProxyGroup>
  <ProxyGroup name="settings">
    <SettingsProxy name="SLIC"
                   label="SLIC"
                   class="vtkSLICSettings"
                   processes="client|dataserver|renderserver">
      <Documentation short_help="SLIC for every render view, and the defaults of new SLIC Render Views.">
        Whether ParaView's Render View composites with SLIC, and the compositing options new SLIC
        Render Views start with (Edit > Settings > SLIC in the GUI). A SLIC Render View follows
        each option until that property is set on the view itself; a Render View composited with
        SLIC follows them all.
      </Documentation>

      <IntVectorProperty name="CompositeEveryRenderViewWithSLIC"
                         label="Composite Every Render View With SLIC"
                         command="SetCompositeEveryRenderView"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Render Views made while this is on composite with SLIC instead of IceT, with the options
          below, so that state files, Python traces and Catalyst scripts that make a Render View
          use SLIC unchanged. Views already made keep what they were made with.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="CompositingAlgorithm"
                         command="SetCompositingAlgorithm"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="SLIC" />
          <Entry value="1" text="BinarySwap" />
          <Entry value="2" text="DirectSend" />
          <Entry value="3" text="RadixK" />
        </EnumerationDomain>
        <Documentation>
          The CompositingAlgorithm new SLIC Render Views start with (the view's CompositingAlgorithm says
          what it does); Render Views composited with SLIC use it too.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ActivePixelEncoding"
                         command="SetActivePixelEncoding"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          The ActivePixelEncoding new SLIC Render Views start with (the view's ActivePixelEncoding says
          what it does); Render Views composited with SLIC use it too.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="AssignmentRule"
                         command="SetAssignmentRule"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Paper" />
          <Entry value="1" text="HostAware" />
        </EnumerationDomain>
        <Documentation>
          The AssignmentRule new SLIC Render Views start with (the view's AssignmentRule says
          what it does); Render Views composited with SLIC use it too.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="RadixK"
                         command="SetRadixK"
                         number_of_elements="1"
                         default_values="8">
        <IntRangeDomain name="range" min="2" />
        <Documentation>
          The RadixK new SLIC Render Views start with (the view's RadixK says
          what it does); Render Views composited with SLIC use it too.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Compression"
                         command="SetCompression"
                         number_of_elements="1"
                         default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Off" />
          <Entry value="1" text="LZ4" />
          <Entry value="2" text="Zstd" />
          <Entry value="3" text="Auto" />
        </EnumerationDomain>
        <Documentation>
          The Compression new SLIC Render Views start with (the view's Compression says
          what it does); Render Views composited with SLIC use it too.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="MarginPixels"
                         command="SetMarginPixels"
                         number_of_elements="1"
                         default_values="1">
        <IntRangeDomain name="range" min="0" />
        <Documentation>
          The MarginPixels new SLIC Render Views start with (the view's MarginPixels says
          what it does); Render Views composited with SLIC use it too.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="FootprintCheck"
                         command="SetFootprintCheck"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          The FootprintCheck new SLIC Render Views start with (the view's FootprintCheck says
          what it does); Render Views composited with SLIC use it too.
        </Documentation>
      </IntVectorProperty>
    </SettingsProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
