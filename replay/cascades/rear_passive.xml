<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>20</height>
  <width>20</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>0.9940618715824571</minHitRate>
    <maxFalseAlarm>0.5810481772840163</maxFalseAlarm>
    <weightTrimRate>1.</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>45</maxWeakCount>
  </stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>ALL</mode>
  </featureParams>
  <stageNum>14</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-1.1698875427246094</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 73 -0.06196548417210579</internalNodes>
          <leafValues>0.3914901912212372 -0.7020442485809326</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 17 -0.006514919921755791</internalNodes>
          <leafValues>0.5910728573799133 -0.30861490964889526</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 68 0.0055550578981637955</internalNodes>
          <leafValues>-0.27274954319000244 0.5505543947219849</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 0.022501762956380844</internalNodes>
          <leafValues>-0.14958398044109344 0.7097479104995728</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 185 -0.015173332765698433</internalNodes>
          <leafValues>0.5530447959899902 -0.15702174603939056</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 79 0.0004345333145465702</internalNodes>
          <leafValues>0.13186953961849213 -0.7864786982536316</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 -0.01243407279253006</internalNodes>
          <leafValues>0.5259469747543335 -0.21623025834560394</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 100 -0.005003500729799271</internalNodes>
          <leafValues>0.5451477766036987 -0.1679341048002243</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 86 -0.0026192585937678814</internalNodes>
          <leafValues>0.5390093922615051 -0.15891723334789276</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 64 0.07668660581111908</internalNodes>
          <leafValues>0.1361081302165985 -0.7050468325614929</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.4381232261657715</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 116 -0.010236091911792755</internalNodes>
          <leafValues>0.6009244322776794 -0.2422836869955063</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 50 -0.00750639196485281</internalNodes>
          <leafValues>0.2430620640516281 -0.5619667768478394</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 118 -0.01759766787290573</internalNodes>
          <leafValues>0.6568447947502136 -0.202081099152565</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 192 -0.010361459106206894</internalNodes>
          <leafValues>0.5197843313217163 -0.2235444039106369</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 175 -0.015200539492070675</internalNodes>
          <leafValues>0.26098036766052246 -0.3990112543106079</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 141 0.0002134715614374727</internalNodes>
          <leafValues>0.21741674840450287 -0.40839624404907227</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 79 -0.00046205439139157534</internalNodes>
          <leafValues>-0.7072112560272217 0.11526881158351898</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 0.030682150274515152</internalNodes>
          <leafValues>-0.12855513393878937 0.7664135694503784</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 -0.018767256289720535</internalNodes>
          <leafValues>0.49521762132644653 -0.13860872387886047</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 129 -0.01606215164065361</internalNodes>
          <leafValues>0.45034125447273254 -0.1687154322862625</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 71 -0.04899176210165024</internalNodes>
          <leafValues>0.2285449504852295 -0.4180806279182434</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 119 -0.0169566310942173</internalNodes>
          <leafValues>0.523650586605072 -0.18106622993946075</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-1.2791081666946411</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 60 0.001830847468227148</internalNodes>
          <leafValues>-0.29439252614974976 0.39130550622940063</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 120 -0.022570990025997162</internalNodes>
          <leafValues>0.5572292804718018 -0.18583758175373077</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 69 0.022309552878141403</internalNodes>
          <leafValues>0.1582757830619812 -0.6833697557449341</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 116 -0.005515166558325291</internalNodes>
          <leafValues>0.34238922595977783 -0.29443442821502686</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 185 -0.020746661350131035</internalNodes>
          <leafValues>0.5514553785324097 -0.16502217948436737</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 54 -0.014666382223367691</internalNodes>
          <leafValues>0.19374169409275055 -0.478853315114975</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 30 -0.010443862527608871</internalNodes>
          <leafValues>0.48194822669029236 -0.19691960513591766</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 185 0.012358186766505241</internalNodes>
          <leafValues>-0.158738911151886 0.5666791796684265</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 0.0005269061075523496</internalNodes>
          <leafValues>0.16311299800872803 -0.5162918567657471</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 32 0.017661552876234055</internalNodes>
          <leafValues>-0.14853158593177795 0.5228821039199829</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 0.0009818468242883682</internalNodes>
          <leafValues>0.11179240792989731 -0.6768444180488586</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 100 -0.004113654140383005</internalNodes>
          <leafValues>0.3784850835800171 -0.18383879959583282</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 59 -0.004545293748378754</internalNodes>
          <leafValues>0.11812520772218704 -0.5730555653572083</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 157 0.00917727593332529</internalNodes>
          <leafValues>-0.145001620054245 0.4680691063404083</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 169 -0.010688450187444687</internalNodes>
          <leafValues>0.5012919902801514 -0.1913776993751526</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-1.103869915008545</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 117 -0.007929837331175804</internalNodes>
          <leafValues>0.450713574886322 -0.2409219741821289</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 192 -0.01712667942047119</internalNodes>
          <leafValues>0.5268211364746094 -0.1742786318063736</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 118 -0.007822944782674313</internalNodes>
          <leafValues>0.3733929395675659 -0.211007222533226</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 0.0010883068898692727</internalNodes>
          <leafValues>0.17185130715370178 -0.4636966288089752</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 45 0.0023177359253168106</internalNodes>
          <leafValues>-0.23497933149337769 0.3333125412464142</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 58 -0.0051985979080200195</internalNodes>
          <leafValues>0.18179602921009064 -0.43083861470222473</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 85 -0.002215074608102441</internalNodes>
          <leafValues>0.4682847559452057 -0.16188576817512512</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 172 -0.016910988837480545</internalNodes>
          <leafValues>0.46317020058631897 -0.1327228844165802</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 160 0.016285788267850876</internalNodes>
          <leafValues>-0.13364100456237793 0.5901559591293335</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 -0.0016863560304045677</internalNodes>
          <leafValues>-0.6220242977142334 0.10684551298618317</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 141 -0.0018753984477370977</internalNodes>
          <leafValues>0.2532840669155121 -0.28260305523872375</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 142 -0.055403511971235275</internalNodes>
          <leafValues>0.37084391713142395 -0.16108839213848114</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 65 -0.03396708145737648</internalNodes>
          <leafValues>0.13775429129600525 -0.5130231976509094</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 57 -0.0026479256339371204</internalNodes>
          <leafValues>0.38950836658477783 -0.18850605189800262</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 -0.011240726336836815</internalNodes>
          <leafValues>0.4109184741973877 -0.22087936103343964</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>20</maxWeakCount>
      <stageThreshold>-1.2822431325912476</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 22 0.015356204472482204</internalNodes>
          <leafValues>-0.19453564286231995 0.5304123163223267</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 18 -0.01479336991906166</internalNodes>
          <leafValues>0.5669729709625244 -0.1379426121711731</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 192 -0.010650880634784698</internalNodes>
          <leafValues>0.3831448256969452 -0.1976943165063858</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 0.0005332991713657975</internalNodes>
          <leafValues>0.09923107922077179 -0.8044416904449463</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 187 -0.028820518404245377</internalNodes>
          <leafValues>0.5597251653671265 -0.13821165263652802</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 -0.0002554035745561123</internalNodes>
          <leafValues>-0.5816893577575684 0.12445537745952606</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 154 -0.010377548635005951</internalNodes>
          <leafValues>0.17931900918483734 -0.3654034733772278</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 86 -0.0034106350503861904</internalNodes>
          <leafValues>0.5009490847587585 -0.14373435080051422</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 172 -0.01965569704771042</internalNodes>
          <leafValues>0.5090569257736206 -0.13323858380317688</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 183 0.022504493594169617</internalNodes>
          <leafValues>-0.12154746800661087 0.521425187587738</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 86 0.004116484895348549</internalNodes>
          <leafValues>-0.11019256711006165 0.5390042066574097</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 0.0012472965754568577</internalNodes>
          <leafValues>0.11035812646150589 -0.5348290205001831</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 104 0.0033399921376258135</internalNodes>
          <leafValues>-0.15217456221580505 0.4107871353626251</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 170 -0.0070139942690730095</internalNodes>
          <leafValues>0.3765318989753723 -0.14394620060920715</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 16 -0.0043869917280972</internalNodes>
          <leafValues>-0.4958995282649994 0.11081992089748383</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 168 -0.011616278439760208</internalNodes>
          <leafValues>0.3989408314228058 -0.13323114812374115</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 185 0.02620210498571396</internalNodes>
          <leafValues>-0.1170400008559227 0.6084251999855042</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 0.00019581147353164852</internalNodes>
          <leafValues>0.13658064603805542 -0.49364984035491943</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 136 -0.029436491429805756</internalNodes>
          <leafValues>0.37244126200675964 -0.17901511490345</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 92 -0.003992447163909674</internalNodes>
          <leafValues>0.4174959063529968 -0.12135663628578186</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>19</maxWeakCount>
      <stageThreshold>-1.0545789003372192</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 130 -0.015354485251009464</internalNodes>
          <leafValues>0.3632398545742035 -0.22868113219738007</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 203 0.01008449587970972</internalNodes>
          <leafValues>-0.13795378804206848 0.5017955303192139</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 186 -0.01937573403120041</internalNodes>
          <leafValues>0.5135396122932434 -0.12148796766996384</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 186 0.026992104947566986</internalNodes>
          <leafValues>-0.11137674003839493 0.5655521750450134</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 -0.0010128635913133621</internalNodes>
          <leafValues>-0.6119122505187988 0.11391802132129669</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 68 0.005864750128239393</internalNodes>
          <leafValues>-0.2259541153907776 0.29984259605407715</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 185 -0.0349162220954895</internalNodes>
          <leafValues>0.6512786746025085 -0.09936213493347168</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 185 0.0141071118414402</internalNodes>
          <leafValues>-0.12738604843616486 0.44762471318244934</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 -0.0026931832544505596</internalNodes>
          <leafValues>0.13818101584911346 -0.46076077222824097</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 86 -0.0030119791626930237</internalNodes>
          <leafValues>0.43180617690086365 -0.15410980582237244</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 10 -0.0013140712399035692</internalNodes>
          <leafValues>-0.6441612839698792 0.08605444431304932</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 93 -0.0036858487874269485</internalNodes>
          <leafValues>0.40549933910369873 -0.14431968331336975</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 82 0.00251408782787621</internalNodes>
          <leafValues>-0.1356150507926941 0.48123443126678467</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 218 -0.06925496459007263</internalNodes>
          <leafValues>-0.6250723600387573 0.0918237492442131</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 157 0.013423137366771698</internalNodes>
          <leafValues>-0.11624154448509216 0.4397180378437042</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 157 -0.003745629219338298</internalNodes>
          <leafValues>0.30126339197158813 -0.18177752196788788</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 84 -0.0024390630424022675</internalNodes>
          <leafValues>0.3971320688724518 -0.11413462460041046</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 0.0004826418007723987</internalNodes>
          <leafValues>0.07358995825052261 -0.6819775700569153</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 -0.0004087184206582606</internalNodes>
          <leafValues>-0.7577652335166931 0.061641570180654526</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>24</maxWeakCount>
      <stageThreshold>-1.2686394453048706</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 17 -0.011596277356147766</internalNodes>
          <leafValues>0.42159780859947205 -0.1697053164243698</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 60 0.004950136877596378</internalNodes>
          <leafValues>-0.20061230659484863 0.3480988144874573</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 54 -0.006773181725293398</internalNodes>
          <leafValues>0.11539094895124435 -0.5756696462631226</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 133 -0.023754287511110306</internalNodes>
          <leafValues>0.34487035870552063 -0.2282533198595047</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 163 0.008568713441491127</internalNodes>
          <leafValues>-0.1460382044315338 0.4798707664012909</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 -0.0011220581363886595</internalNodes>
          <leafValues>-0.6211664080619812 0.12323212623596191</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 202 -0.007994079031050205</internalNodes>
          <leafValues>0.4343339204788208 -0.14757691323757172</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 0.0008187880739569664</internalNodes>
          <leafValues>0.09726370126008987 -0.6348652839660645</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 48 -0.007861675694584846</internalNodes>
          <leafValues>0.2778140604496002 -0.21072784066200256</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 94 -0.0033446750603616238</internalNodes>
          <leafValues>0.40513867139816284 -0.1307976394891739</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 189 -0.011364072561264038</internalNodes>
          <leafValues>0.35742563009262085 -0.14660882949829102</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 0.0006622677901759744</internalNodes>
          <leafValues>0.13099923729896545 -0.4001603126525879</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 108 -0.0058761704713106155</internalNodes>
          <leafValues>0.34507304430007935 -0.14879699051380157</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 102 0.003584918798878789</internalNodes>
          <leafValues>-0.1689237505197525 0.38196370005607605</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 -0.0005329643609002233</internalNodes>
          <leafValues>-0.4946252405643463 0.11198791116476059</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 163 -0.005488263443112373</internalNodes>
          <leafValues>0.33628180623054504 -0.15159641206264496</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 51 -0.012816553935408592</internalNodes>
          <leafValues>0.11646988987922668 -0.4433152675628662</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 -0.03943352401256561</internalNodes>
          <leafValues>0.5097073316574097 -0.09744849056005478</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 185 -0.010445842519402504</internalNodes>
          <leafValues>0.31551459431648254 -0.1383635699748993</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 143 -0.07461730390787125</internalNodes>
          <leafValues>0.3207572102546692 -0.14869721233844757</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 194 -0.011522073298692703</internalNodes>
          <leafValues>0.3052186071872711 -0.16381728649139404</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 141 -0.023615648970007896</internalNodes>
          <leafValues>-0.7598810791969299 0.06419967114925385</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 212 -0.03898126631975174</internalNodes>
          <leafValues>0.4221760630607605 -0.12016908079385757</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 219 0.06628209352493286</internalNodes>
          <leafValues>0.09282129257917404 -0.49950751662254333</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>31</maxWeakCount>
      <stageThreshold>-1.2869489192962646</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 25 -0.023536596447229385</internalNodes>
          <leafValues>0.4064315855503082 -0.157797172665596</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 159 -0.01181250810623169</internalNodes>
          <leafValues>0.48401451110839844 -0.1221742257475853</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 0.002263803966343403</internalNodes>
          <leafValues>0.09837022423744202 -0.5877698659896851</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 118 -0.006626012735068798</internalNodes>
          <leafValues>0.25246569514274597 -0.21006007492542267</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 181 -0.014358493499457836</internalNodes>
          <leafValues>0.38249558210372925 -0.13345785439014435</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 172 -0.02663246914744377</internalNodes>
          <leafValues>0.45102444291114807 -0.09838928282260895</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 166 0.03703499212861061</internalNodes>
          <leafValues>-0.07719740271568298 0.6081971526145935</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 71 -0.05209590494632721</internalNodes>
          <leafValues>0.13161638379096985 -0.3737015426158905</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 116 -0.006137074436992407</internalNodes>
          <leafValues>0.24401557445526123 -0.17645347118377686</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 0.0020444905385375023</internalNodes>
          <leafValues>0.06810037046670914 -0.708240270614624</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 60 0.0007868095999583602</internalNodes>
          <leafValues>-0.25278356671333313 0.18112148344516754</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 197 0.0023748904932290316</internalNodes>
          <leafValues>-0.09236520528793335 0.45601987838745117</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 128 -0.01464427262544632</internalNodes>
          <leafValues>0.3427346348762512 -0.11857850849628448</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 212 -0.045005105435848236</internalNodes>
          <leafValues>0.43215063214302063 -0.10665157437324524</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 79 0.00044729840010404587</internalNodes>
          <leafValues>0.0692875012755394 -0.7004607915878296</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 79 -0.0004126688581891358</internalNodes>
          <leafValues>-0.5980972051620483 0.07550466060638428</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 98 -0.004163371864706278</internalNodes>
          <leafValues>0.32535406947135925 -0.1469239592552185</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 123 -0.04622527211904526</internalNodes>
          <leafValues>-0.7885102033615112 0.059717316180467606</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 140 -0.008656329475343227</internalNodes>
          <leafValues>0.2565651535987854 -0.17094846069812775</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 -0.03176950663328171</internalNodes>
          <leafValues>0.46813827753067017 -0.1062127873301506</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 55 0.009390035644173622</internalNodes>
          <leafValues>0.09402678161859512 -0.510888934135437</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 151 -0.0051689655520021915</internalNodes>
          <leafValues>0.29699593782424927 -0.14627626538276672</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 189 -0.019207745790481567</internalNodes>
          <leafValues>0.3484379053115845 -0.10065729916095734</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 182 -0.014014078304171562</internalNodes>
          <leafValues>0.31116387248039246 -0.11567718535661697</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 173 0.015463106334209442</internalNodes>
          <leafValues>-0.10468073189258575 0.38411399722099304</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 203 0.007316600531339645</internalNodes>
          <leafValues>-0.11872143298387527 0.2972915470600128</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 201 0.0013630144530907273</internalNodes>
          <leafValues>0.08673562854528427 -0.44377753138542175</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 199 -0.002014600671827793</internalNodes>
          <leafValues>0.384137362241745 -0.10721425712108612</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 199 0.0015902589075267315</internalNodes>
          <leafValues>-0.10713297128677368 0.3615681231021881</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 178 -0.025321805849671364</internalNodes>
          <leafValues>0.2520696818828583 -0.1429441273212433</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 58 0.017068007960915565</internalNodes>
          <leafValues>0.05662455037236214 -0.6407886147499084</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>30</maxWeakCount>
      <stageThreshold>-1.123719334602356</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 131 -0.021558620035648346</internalNodes>
          <leafValues>0.3193768858909607 -0.18463999032974243</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 -0.0007380737806670368</internalNodes>
          <leafValues>-0.5885154604911804 0.08754246681928635</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 0.011615201830863953</internalNodes>
          <leafValues>-0.17642205953598022 0.2989974021911621</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 149 -0.0037453705444931984</internalNodes>
          <leafValues>0.31994229555130005 -0.15239210426807404</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 201 -0.0012624377850443125</internalNodes>
          <leafValues>-0.4770577847957611 0.10489167273044586</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 169 0.023324765264987946</internalNodes>
          <leafValues>-0.09856618940830231 0.4856676161289215</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 53 0.05163854360580444</internalNodes>
          <leafValues>-0.10334151983261108 0.4595144987106323</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 219 0.10171288251876831</internalNodes>
          <leafValues>0.05888736993074417 -0.8193303942680359</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 160 -0.02371816337108612</internalNodes>
          <leafValues>0.42244818806648254 -0.11199622601270676</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 27 0.005976691842079163</internalNodes>
          <leafValues>-0.12834081053733826 0.33867424726486206</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 142 -0.07027823477983475</internalNodes>
          <leafValues>0.3116002082824707 -0.13993851840496063</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 193 -0.018847068771719933</internalNodes>
          <leafValues>0.39663562178611755 -0.10039817541837692</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 78 -0.0005982718430459499</internalNodes>
          <leafValues>-0.6366626620292664 0.06590486317873001</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 184 -0.00876542553305626</internalNodes>
          <leafValues>0.29013368487358093 -0.1460086703300476</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 188 -0.01830410584807396</internalNodes>
          <leafValues>0.3919939696788788 -0.10465391725301743</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 168 -0.015610878355801105</internalNodes>
          <leafValues>0.3622843325138092 -0.10415558516979218</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 78 0.0006578341126441956</internalNodes>
          <leafValues>0.06433870643377304 -0.6986584663391113</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 -0.009332120418548584</internalNodes>
          <leafValues>0.229295551776886 -0.18100868165493011</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 163 -0.013510020449757576</internalNodes>
          <leafValues>0.4356051981449127 -0.10924378037452698</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 0.0004337054560892284</internalNodes>
          <leafValues>0.100325807929039 -0.3908592164516449</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 8 0.0064239585772156715</internalNodes>
          <leafValues>-0.12084949016571045 0.3423581123352051</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 0.02716922014951706</internalNodes>
          <leafValues>0.060663606971502304 -0.6453272104263306</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 0.0006271493039093912</internalNodes>
          <leafValues>0.10630548745393753 -0.354710191488266</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 41 0.009856387972831726</internalNodes>
          <leafValues>0.050770070403814316 -0.7172014713287354</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 80 -0.0016023337375372648</internalNodes>
          <leafValues>0.325104683637619 -0.12448156625032425</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 87 0.0077355364337563515</internalNodes>
          <leafValues>-0.07591886818408966 0.5324913859367371</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 15 -0.007122843060642481</internalNodes>
          <leafValues>0.3464601933956146 -0.11722623556852341</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 61 -0.0024806351866573095</internalNodes>
          <leafValues>0.12124044448137283 -0.34075266122817993</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 180 -0.01575896516442299</internalNodes>
          <leafValues>0.3303692638874054 -0.10219850391149521</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 177 -0.0036415739450603724</internalNodes>
          <leafValues>0.2286517173051834 -0.14689382910728455</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>31</maxWeakCount>
      <stageThreshold>-1.095725178718567</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 18 -0.006568324752151966</internalNodes>
          <leafValues>0.3141360580921173 -0.20395874977111816</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 0.01056027039885521</internalNodes>
          <leafValues>-0.17440178990364075 0.2742193043231964</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 60 0.0006037909188307822</internalNodes>
          <leafValues>-0.26581209897994995 0.16551250219345093</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 10 0.0006961469771340489</internalNodes>
          <leafValues>0.10860088467597961 -0.47362929582595825</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 214 0.013854354619979858</internalNodes>
          <leafValues>-0.14317338168621063 0.3120601177215576</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 49 -0.004886620678007603</internalNodes>
          <leafValues>0.09967635571956635 -0.38392773270606995</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 38 0.02333257347345352</internalNodes>
          <leafValues>-0.12391911447048187 0.3553510010242462</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 124 -0.0039377640932798386</internalNodes>
          <leafValues>0.2993490397930145 -0.12085866183042526</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 211 0.0791512280702591</internalNodes>
          <leafValues>-0.057504668831825256 0.6377841830253601</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 121 0.03763744235038757</internalNodes>
          <leafValues>0.0584060475230217 -0.7623254656791687</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 84 -0.002269282005727291</internalNodes>
          <leafValues>0.31630510091781616 -0.12128273397684097</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 141 -0.0008908365853130817</internalNodes>
          <leafValues>0.14962799847126007 -0.23944121599197388</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 -0.0007545341504737735</internalNodes>
          <leafValues>-0.41197559237480164 0.08916264772415161</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 177 0.06659449636936188</internalNodes>
          <leafValues>-0.052156541496515274 0.7627664804458618</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 0.001140667125582695</internalNodes>
          <leafValues>0.06394798308610916 -0.6463105082511902</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 162 -0.012166794389486313</internalNodes>
          <leafValues>0.3039267063140869 -0.13298454880714417</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 206 -0.020670965313911438</internalNodes>
          <leafValues>0.3632657527923584 -0.10583194345235825</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 0.008891208097338676</internalNodes>
          <leafValues>-0.12807978689670563 0.2713943421840668</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 198 0.0021267631091177464</internalNodes>
          <leafValues>-0.1015743687748909 0.3695705831050873</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 168 -0.031061800196766853</internalNodes>
          <leafValues>0.5059319734573364 -0.06594672054052353</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 74 -0.15235523879528046</internalNodes>
          <leafValues>0.11538837105035782 -0.365390807390213</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 36 -0.028314679861068726</internalNodes>
          <leafValues>0.3199681341648102 -0.12500566244125366</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 83 -0.001834353432059288</internalNodes>
          <leafValues>0.3123916983604431 -0.10515899211168289</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 176 -0.01910126954317093</internalNodes>
          <leafValues>0.3189685642719269 -0.09981349110603333</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 66 0.007568996399641037</internalNodes>
          <leafValues>-0.11967765539884567 0.36798718571662903</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 194 -0.03125610202550888</internalNodes>
          <leafValues>0.4045340418815613 -0.08049368113279343</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 -0.0004371804534457624</internalNodes>
          <leafValues>-0.454813152551651 0.08281127363443375</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 28 0.004690542817115784</internalNodes>
          <leafValues>0.07614507526159286 -0.44795453548431396</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 187 -0.0333423912525177</internalNodes>
          <leafValues>0.36971354484558105 -0.08853896707296371</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 57 -0.0018874360248446465</internalNodes>
          <leafValues>0.2591341733932495 -0.12344713509082794</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 168 0.026635218411684036</internalNodes>
          <leafValues>-0.07660897821187973 0.51263827085495</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>38</maxWeakCount>
      <stageThreshold>-1.0715954303741455</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 17 -0.0143470773473382</internalNodes>
          <leafValues>0.3611401319503784 -0.1402127593755722</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 215 0.02458924986422062</internalNodes>
          <leafValues>-0.09238039702177048 0.5131446719169617</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 127 -0.002267807722091675</internalNodes>
          <leafValues>0.21022433042526245 -0.21515531837940216</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 -0.0006801678100600839</internalNodes>
          <leafValues>-0.4751012325286865 0.08049745857715607</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 76 -0.0010383131448179483</internalNodes>
          <leafValues>0.3602314293384552 -0.12173301726579666</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 122 -0.018042579293251038</internalNodes>
          <leafValues>-0.45363229513168335 0.08984243124723434</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 47 0.0003092942060902715</internalNodes>
          <leafValues>-0.25484633445739746 0.14748705923557281</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 165 0.028791334480047226</internalNodes>
          <leafValues>0.060926686972379684 -0.5445114374160767</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 -0.0008462403202429414</internalNodes>
          <leafValues>-0.37874677777290344 0.07974972575902939</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 198 -0.0015343467239290476</internalNodes>
          <leafValues>0.29573026299476624 -0.11000475287437439</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 90 -0.0014904136769473553</internalNodes>
          <leafValues>0.22895292937755585 -0.13574016094207764</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 0.03424641489982605</internalNodes>
          <leafValues>-0.06279781460762024 0.47410887479782104</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 162 -0.01996971294283867</internalNodes>
          <leafValues>0.4132135808467865 -0.08939006924629211</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 70 -0.04187552630901337</internalNodes>
          <leafValues>0.0881943553686142 -0.43573617935180664</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 0.0005209582159295678</internalNodes>
          <leafValues>0.07400931417942047 -0.44696301221847534</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 214 0.023377593606710434</internalNodes>
          <leafValues>-0.0957799106836319 0.3414263129234314</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 7 0.0036589456722140312</internalNodes>
          <leafValues>0.043363526463508606 -0.6292022466659546</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 118 -0.008051964454352856</internalNodes>
          <leafValues>0.1833338737487793 -0.145139679312706</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 188 -0.00507749617099762</internalNodes>
          <leafValues>0.19541718065738678 -0.12716306746006012</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 191 -0.014858435839414597</internalNodes>
          <leafValues>0.28821977972984314 -0.11410249769687653</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 179 -0.1317823827266693</internalNodes>
          <leafValues>-0.7156726717948914 0.040821343660354614</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 161 -0.003202749416232109</internalNodes>
          <leafValues>0.19740402698516846 -0.14204007387161255</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 211 0.0599338561296463</internalNodes>
          <leafValues>-0.06437037140130997 0.45081499218940735</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 0.0007244246662594378</internalNodes>
          <leafValues>0.05865367129445076 -0.4867170751094818</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 210 -0.021191585808992386</internalNodes>
          <leafValues>0.2824230194091797 -0.09745221585035324</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 44 -0.0003654922475107014</internalNodes>
          <leafValues>0.08864061534404755 -0.32231277227401733</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 -0.0012957564322277904</internalNodes>
          <leafValues>0.2906572222709656 -0.09651729464530945</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 185 -0.019182659685611725</internalNodes>
          <leafValues>0.27621716260910034 -0.10204575210809708</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 168 0.016460079699754715</internalNodes>
          <leafValues>-0.09100256860256195 0.37462863326072693</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 78 -0.00033628795063123107</internalNodes>
          <leafValues>-0.4200321435928345 0.07299114763736725</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 200 -0.0005103967851027846</internalNodes>
          <leafValues>-0.3184688687324524 0.08690384775400162</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 187 -0.01021258719265461</internalNodes>
          <leafValues>0.2318035364151001 -0.12056903541088104</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 160 -0.013273632153868675</internalNodes>
          <leafValues>0.28193941712379456 -0.12007211148738861</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 56 0.0012495104456320405</internalNodes>
          <leafValues>-0.12919069826602936 0.23910529911518097</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 42 0.27262717485427856</internalNodes>
          <leafValues>-0.04747776687145233 0.5745390057563782</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 177 -0.006695903372019529</internalNodes>
          <leafValues>0.2210848480463028 -0.11268246173858643</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 145 0.019372496753931046</internalNodes>
          <leafValues>0.06394311040639877 -0.4387935996055603</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 156 -0.050409380346536636</internalNodes>
          <leafValues>-0.47906848788261414 0.05466136708855629</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>45</maxWeakCount>
      <stageThreshold>-1.1605353355407715</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 110 -0.0038472311571240425</internalNodes>
          <leafValues>0.28156447410583496 -0.20811676979064941</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 0.03861910104751587</internalNodes>
          <leafValues>-0.08905220776796341 0.45059484243392944</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 174 -0.007544843479990959</internalNodes>
          <leafValues>0.12206736207008362 -0.3531331717967987</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 141 0.0038036219775676727</internalNodes>
          <leafValues>0.06034882739186287 -0.5466604828834534</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 30 -0.0065023452043533325</internalNodes>
          <leafValues>0.23524482548236847 -0.14872941374778748</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 19 -0.0027940794825553894</internalNodes>
          <leafValues>0.3017975986003876 -0.10961652547121048</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 105 -0.008784003555774689</internalNodes>
          <leafValues>-0.5513418316841125 0.0636264905333519</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 182 -0.02348089963197708</internalNodes>
          <leafValues>0.35424819588661194 -0.09376213699579239</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 91 -0.002182957250624895</internalNodes>
          <leafValues>0.2569063603878021 -0.12069857120513916</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 14 -0.0008365226676687598</internalNodes>
          <leafValues>-0.36008962988853455 0.08300215005874634</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 111 -0.005280733108520508</internalNodes>
          <leafValues>-0.5215275883674622 0.05186329409480095</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 147 -0.009554781019687653</internalNodes>
          <leafValues>0.3501951992511749 -0.08512847870588303</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 146 -0.0024738709907978773</internalNodes>
          <leafValues>0.24317514896392822 -0.12281995266675949</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 150 0.032364338636398315</internalNodes>
          <leafValues>0.04336559772491455 -0.7294895648956299</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 153 -0.06251883506774902</internalNodes>
          <leafValues>-0.7545082569122314 0.030745547264814377</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 60 0.007839277386665344</internalNodes>
          <leafValues>-0.11554645746946335 0.25202783942222595</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 41 -0.005161828827112913</internalNodes>
          <leafValues>-0.45279839634895325 0.06714189797639847</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 114 0.0045394450426101685</internalNodes>
          <leafValues>-0.07882772386074066 0.3836494982242584</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 114 -0.002805034862831235</internalNodes>
          <leafValues>0.20383191108703613 -0.1610075980424881</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 43 0.05058452859520912</internalNodes>
          <leafValues>0.04667361453175545 -0.6693981885910034</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 91 0.005488938186317682</internalNodes>
          <leafValues>-0.09491856396198273 0.3288247883319855</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 6 -0.0015998783055692911</internalNodes>
          <leafValues>0.27839264273643494 -0.09757719188928604</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 160 0.04745693504810333</internalNodes>
          <leafValues>-0.04624224454164505 0.5617451071739197</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 160 -0.029528088867664337</internalNodes>
          <leafValues>0.41019001603126526 -0.07246081531047821</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 0.011722085997462273</internalNodes>
          <leafValues>-0.10790471732616425 0.24608737230300903</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 79 0.0002736818860284984</internalNodes>
          <leafValues>0.06782620400190353 -0.45495134592056274</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 155 -0.01967446878552437</internalNodes>
          <leafValues>0.507535994052887 -0.05899515748023987</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 216 0.022273672744631767</internalNodes>
          <leafValues>-0.09469742327928543 0.29518547654151917</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 20 -0.003189565148204565</internalNodes>
          <leafValues>0.32704222202301025 -0.0816257894039154</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 126 0.01229205634444952</internalNodes>
          <leafValues>0.05110689625144005 -0.5492307543754578</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 99 -0.0038693821988999844</internalNodes>
          <leafValues>0.2570860683917999 -0.11072873324155807</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 79 -0.0006067805807106197</internalNodes>
          <leafValues>-0.5897640585899353 0.04884651303291321</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 158 -0.003997080493718386</internalNodes>
          <leafValues>0.20287396013736725 -0.13039204478263855</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 183 -0.020450450479984283</internalNodes>
          <leafValues>0.3548080623149872 -0.07753321528434753</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 152 -0.050414588302373886</internalNodes>
          <leafValues>-0.7439274191856384 0.04411839693784714</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 165 -0.002493205713108182</internalNodes>
          <leafValues>0.07688280940055847 -0.3305412530899048</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 138 -0.017704494297504425</internalNodes>
          <leafValues>0.2207455039024353 -0.12701943516731262</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 85 -0.0017825127579271793</internalNodes>
          <leafValues>0.2307201474905014 -0.11048846691846848</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 84 0.003555688541382551</internalNodes>
          <leafValues>-0.07472093403339386 0.35426411032676697</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 35 -0.0005617752904072404</internalNodes>
          <leafValues>0.18952089548110962 -0.14286857843399048</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 201 0.001661786693148315</internalNodes>
          <leafValues>0.060659732669591904 -0.46287691593170166</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 135 -2.346422479604371e-05</internalNodes>
          <leafValues>0.09839010238647461 -0.2502344250679016</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 148 0.004511031322181225</internalNodes>
          <leafValues>-0.08230771124362946 0.33609598875045776</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 137 -0.01451575942337513</internalNodes>
          <leafValues>0.18009571731090546 -0.12827187776565552</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 0.00102590536698699</internalNodes>
          <leafValues>0.07500502467155457 -0.35396018624305725</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>39</maxWeakCount>
      <stageThreshold>-1.0546505451202393</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 36 -0.024203792214393616</internalNodes>
          <leafValues>0.34446361660957336 -0.1675737500190735</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 89 -0.0014648579526692629</internalNodes>
          <leafValues>0.28560933470726013 -0.15153196454048157</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 60 0.0040784976445138454</internalNodes>
          <leafValues>-0.18024848401546478 0.2328607589006424</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 97 -0.004324277862906456</internalNodes>
          <leafValues>-0.5908004641532898 0.06498698890209198</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 -0.01791657879948616</internalNodes>
          <leafValues>0.2476244419813156 -0.14807891845703125</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 205 0.018338235095143318</internalNodes>
          <leafValues>-0.11344994604587555 0.29968681931495667</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 0.002934624906629324</internalNodes>
          <leafValues>0.06251931190490723 -0.5671318769454956</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 206 -0.030568258836865425</internalNodes>
          <leafValues>0.41397717595100403 -0.08425746113061905</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 209 0.013893908821046352</internalNodes>
          <leafValues>-0.11161613464355469 0.3431663513183594</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 151 -0.006560266949236393</internalNodes>
          <leafValues>0.2782547175884247 -0.12002178281545639</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 39 0.006133798509836197</internalNodes>
          <leafValues>0.07641688734292984 -0.46770867705345154</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 63 -0.010086847469210625</internalNodes>
          <leafValues>0.059689175337553024 -0.4847959578037262</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 134 -0.0067699444480240345</internalNodes>
          <leafValues>0.19532610476016998 -0.16051720082759857</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 77 -0.0018697784980759025</internalNodes>
          <leafValues>0.4581204950809479 -0.06573589146137238</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 88 -0.0018294292967766523</internalNodes>
          <leafValues>-0.4410530626773834 0.07022365927696228</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 139 0.02980720065534115</internalNodes>
          <leafValues>-0.11606191098690033 0.2563630938529968</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 79 -0.00028185168048366904</internalNodes>
          <leafValues>-0.40077924728393555 0.0742260068655014</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 107 -0.02019401453435421</internalNodes>
          <leafValues>-0.6674206256866455 0.0365520641207695</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 82 -0.00184989208355546</internalNodes>
          <leafValues>0.24590198695659637 -0.11525209993124008</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 66 0.01435929536819458</internalNodes>
          <leafValues>-0.07864444702863693 0.3646797239780426</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 160 -0.007329919841140509</internalNodes>
          <leafValues>0.24882590770721436 -0.13607032597064972</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 0.0014872869942337275</internalNodes>
          <leafValues>0.0546635203063488 -0.5530512928962708</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 83 -0.0010470413835719228</internalNodes>
          <leafValues>0.22434969246387482 -0.13644950091838837</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 83 0.001178729347884655</internalNodes>
          <leafValues>-0.11366958916187286 0.2525804936885834</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 171 -0.008385909721255302</internalNodes>
          <leafValues>0.22308853268623352 -0.12413658201694489</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 37 0.03466635197401047</internalNodes>
          <leafValues>-0.10294589400291443 0.28817370533943176</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 135 -0.027995292097330093</internalNodes>
          <leafValues>-0.6819705367088318 0.04362761229276657</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 -0.00025517429457977414</internalNodes>
          <leafValues>-0.47297346591949463 0.04940064251422882</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 19 -0.005784273147583008</internalNodes>
          <leafValues>0.36606428027153015 -0.07528486847877502</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 67 -0.008491000160574913</internalNodes>
          <leafValues>0.10342749208211899 -0.2470507174730301</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 191 -0.01713378354907036</internalNodes>
          <leafValues>0.28195688128471375 -0.09491730481386185</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 188 -0.010994389653205872</internalNodes>
          <leafValues>0.23289310932159424 -0.10628263652324677</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 185 -0.012371014803647995</internalNodes>
          <leafValues>0.2277829349040985 -0.11120478808879852</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 177 -0.013217411935329437</internalNodes>
          <leafValues>0.2872370183467865 -0.08797101676464081</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 208 -0.00631391815841198</internalNodes>
          <leafValues>0.23566076159477234 -0.10859862715005875</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 78 -0.0005102336872369051</internalNodes>
          <leafValues>-0.5534042119979858 0.05006509646773338</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 103 0.01327766664326191</internalNodes>
          <leafValues>0.03262019157409668 -0.6579636335372925</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 198 0.004446439445018768</internalNodes>
          <leafValues>-0.06341032683849335 0.4573507308959961</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 186 -0.01916627585887909</internalNodes>
          <leafValues>0.27606940269470215 -0.0945308655500412</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>44</maxWeakCount>
      <stageThreshold>-1.1660196781158447</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 9 -0.0010944206733256578</internalNodes>
          <leafValues>0.2589450478553772 -0.23678810894489288</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 29 0.010403767228126526</internalNodes>
          <leafValues>-0.14029207825660706 0.31391817331314087</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 144 -0.002755857538431883</internalNodes>
          <leafValues>-0.497424453496933 0.07273588329553604</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 60 0.007674054708331823</internalNodes>
          <leafValues>-0.135505810379982 0.2524530589580536</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 118 -0.007386174518615007</internalNodes>
          <leafValues>0.20905525982379913 -0.17952190339565277</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 106 -0.010933236218988895</internalNodes>
          <leafValues>-0.6275449991226196 0.04991636797785759</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 95 -0.0029717041179537773</internalNodes>
          <leafValues>0.27904659509658813 -0.1118636354804039</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 167 0.03736819326877594</internalNodes>
          <leafValues>-0.06895044445991516 0.43811699748039246</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 0 -0.000457438116427511</internalNodes>
          <leafValues>-0.3924643397331238 0.08059031516313553</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 0.00030822609551250935</internalNodes>
          <leafValues>0.06112378463149071 -0.44787657260894775</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 46 -0.004468133207410574</internalNodes>
          <leafValues>0.07760853320360184 -0.3517168164253235</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 204 -0.011431876569986343</internalNodes>
          <leafValues>0.43443456292152405 -0.07436937838792801</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 72 -0.009736481122672558</internalNodes>
          <leafValues>0.2485061138868332 -0.1128750741481781</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 76 0.0005035725189372897</internalNodes>
          <leafValues>-0.10411220788955688 0.2737669050693512</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 213 -0.006241426803171635</internalNodes>
          <leafValues>0.23860004544258118 -0.1236136257648468</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 112 -0.004349874332547188</internalNodes>
          <leafValues>0.24453093111515045 -0.12188033014535904</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 18 0.0023275972343981266</internalNodes>
          <leafValues>-0.07486535608768463 0.37473708391189575</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 207 0.027281176298856735</internalNodes>
          <leafValues>-0.10037356615066528 0.35040149092674255</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 -0.0008326646639034152</internalNodes>
          <leafValues>-0.5608769059181213 0.054035261273384094</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 33 0.005417745094746351</internalNodes>
          <leafValues>-0.16488777101039886 0.17412562668323517</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 147 0.006738939322531223</internalNodes>
          <leafValues>-0.07035351544618607 0.39447784423828125</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 111 -0.0030488367192447186</internalNodes>
          <leafValues>-0.40295299887657166 0.07277321815490723</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 76 -0.0006216070032678545</internalNodes>
          <leafValues>0.22442469000816345 -0.1120392307639122</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 113 0.018468696624040604</internalNodes>
          <leafValues>0.035926081240177155 -0.6876723170280457</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 192 -0.007733462378382683</internalNodes>
          <leafValues>0.16876326501369476 -0.14758682250976562</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 53 0.06173200532793999</internalNodes>
          <leafValues>-0.07316252589225769 0.39244866371154785</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 125 -0.0026063041295856237</internalNodes>
          <leafValues>0.2170991152524948 -0.11714934557676315</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 75 -0.26090651750564575</internalNodes>
          <leafValues>0.12122953683137894 -0.23867645859718323</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 -0.0008823807584121823</internalNodes>
          <leafValues>0.37239930033683777 -0.07983343303203583</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 96 0.001574087655171752</internalNodes>
          <leafValues>-0.09422075748443604 0.28732994198799133</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 217 0.0311136394739151</internalNodes>
          <leafValues>-0.03813965618610382 0.6385143399238586</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 195 0.0005722143105231225</internalNodes>
          <leafValues>-0.08719566464424133 0.2879476249217987</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 79 -0.0007150505552999675</internalNodes>
          <leafValues>-0.7707875967025757 0.03683120384812355</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 197 0.0017169869970530272</internalNodes>
          <leafValues>-0.09547794610261917 0.2872038781642914</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 101 -0.013458792120218277</internalNodes>
          <leafValues>-0.7033001184463501 0.04044158756732941</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 115 -0.002675026888027787</internalNodes>
          <leafValues>0.1636696457862854 -0.16687917709350586</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 79 0.0003029508807230741</internalNodes>
          <leafValues>0.0554279126226902 -0.4858837127685547</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 89 0.0010359742445871234</internalNodes>
          <leafValues>-0.0933985710144043 0.3052118718624115</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 81 0.0016592799220234156</internalNodes>
          <leafValues>-0.09579158574342728 0.297660231590271</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 164 -0.06271250545978546</internalNodes>
          <leafValues>-0.415707528591156 0.06414353102445602</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 163 0.022966012358665466</internalNodes>
          <leafValues>-0.07367433607578278 0.3539465069770813</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 10 -0.0013802084140479565</internalNodes>
          <leafValues>-0.6326640248298645 0.04643397405743599</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 21 0.002029568422585726</internalNodes>
          <leafValues>0.07480237632989883 -0.31439271569252014</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 40 0.001837781397625804</internalNodes>
          <leafValues>-0.1435445100069046 0.18388807773590088</leafValues>
        </_>
      </weakClassifiers>
    </_>
  </stages>
  <features>
    <_>
      <rects>
        <_>14 13 2 1 -1.0</_>
        <_>15 13 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 15 2 1 -1.0</_>
        <_>9 15 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 19 2 1 -1.0</_>
        <_>2 19 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 19 2 1 -1.0</_>
        <_>12 19 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 2 2 2 -1.0</_>
        <_>19 2 1 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 11 2 2 -1.0</_>
        <_>13 11 1 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 6 2 3 -1.0</_>
        <_>19 6 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 10 2 4 -1.0</_>
        <_>12 10 1 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 10 2 10 -1.0</_>
        <_>19 10 1 10 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 14 4 1 -1.0</_>
        <_>2 14 2 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 18 4 1 -1.0</_>
        <_>10 18 2 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 18 4 1 -1.0</_>
        <_>12 18 2 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 19 4 1 -1.0</_>
        <_>3 19 2 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 19 4 1 -1.0</_>
        <_>14 19 2 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 18 4 2 -1.0</_>
        <_>16 18 2 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 2 4 4 -1.0</_>
        <_>18 2 2 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 11 4 5 -1.0</_>
        <_>8 11 2 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 13 4 5 -1.0</_>
        <_>2 13 2 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 14 4 5 -1.0</_>
        <_>2 14 2 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 14 4 5 -1.0</_>
        <_>16 14 2 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 14 4 5 -1.0</_>
        <_>17 14 2 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 15 4 5 -1.0</_>
        <_>10 15 2 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 8 4 8 -1.0</_>
        <_>18 8 2 8 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 9 4 9 -1.0</_>
        <_>18 9 2 9 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 4 11 -1.0</_>
        <_>2 2 2 11 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 4 15 -1.0</_>
        <_>2 1 2 15 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 19 6 1 -1.0</_>
        <_>7 19 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 6 2 -1.0</_>
        <_>3 7 3 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 14 6 2 -1.0</_>
        <_>9 14 3 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 2 6 4 -1.0</_>
        <_>15 2 3 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 4 6 4 -1.0</_>
        <_>4 4 3 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 14 6 4 -1.0</_>
        <_>17 14 3 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 3 6 5 -1.0</_>
        <_>16 3 3 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 14 6 5 -1.0</_>
        <_>17 14 3 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 14 6 6 -1.0</_>
        <_>17 14 3 6 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 13 6 7 -1.0</_>
        <_>14 13 3 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 6 10 -1.0</_>
        <_>3 5 3 10 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 7 6 10 -1.0</_>
        <_>17 7 3 10 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 7 8 4 -1.0</_>
        <_>16 7 4 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 13 12 1 -1.0</_>
        <_>10 13 6 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 17 12 1 -1.0</_>
        <_>14 17 6 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 19 12 1 -1.0</_>
        <_>10 19 6 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 1 16 19 -1.0</_>
        <_>11 1 8 19 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 17 18 3 -1.0</_>
        <_>10 17 9 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 10 1 6 -1.0</_>
        <_>4 13 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 14 1 6 -1.0</_>
        <_>6 17 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 5 1 12 -1.0</_>
        <_>16 11 1 6 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 18 3 2 -1.0</_>
        <_>15 19 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 3 6 -1.0</_>
        <_>6 3 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 8 3 8 -1.0</_>
        <_>1 12 3 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 6 3 10 -1.0</_>
        <_>2 11 3 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 4 3 14 -1.0</_>
        <_>2 11 3 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 9 4 6 -1.0</_>
        <_>3 12 4 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 12 4 8 -1.0</_>
        <_>4 16 4 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 7 4 10 -1.0</_>
        <_>14 12 4 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 4 18 -1.0</_>
        <_>10 9 4 9 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 5 2 -1.0</_>
        <_>4 1 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 15 5 2 -1.0</_>
        <_>9 16 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 10 5 6 -1.0</_>
        <_>14 13 5 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 7 5 10 -1.0</_>
        <_>2 12 5 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 18 6 2 -1.0</_>
        <_>4 19 6 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 10 6 4 -1.0</_>
        <_>4 12 6 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 7 10 -1.0</_>
        <_>0 10 7 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 7 10 -1.0</_>
        <_>0 11 7 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 1 7 18 -1.0</_>
        <_>13 10 7 9 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 5 8 12 -1.0</_>
        <_>10 11 8 6 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 9 2 -1.0</_>
        <_>4 1 9 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 10 10 4 -1.0</_>
        <_>0 12 10 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 18 11 2 -1.0</_>
        <_>8 19 11 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 12 18 -1.0</_>
        <_>2 9 12 9 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 12 18 -1.0</_>
        <_>0 10 12 9 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 8 13 8 -1.0</_>
        <_>4 12 13 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 14 14 2 -1.0</_>
        <_>2 15 14 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 6 17 10 -1.0</_>
        <_>1 11 17 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 4 18 14 -1.0</_>
        <_>2 11 18 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 18 16 -1.0</_>
        <_>0 11 18 8 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 9 3 1 -1.0</_>
        <_>1 9 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 13 3 1 -1.0</_>
        <_>18 13 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 18 3 1 -1.0</_>
        <_>10 18 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 19 3 1 -1.0</_>
        <_>8 19 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 3 2 -1.0</_>
        <_>3 2 1 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 3 2 -1.0</_>
        <_>1 5 1 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 5 3 3 -1.0</_>
        <_>17 5 1 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 7 3 3 -1.0</_>
        <_>2 7 1 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 9 3 3 -1.0</_>
        <_>18 9 1 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 3 4 -1.0</_>
        <_>1 1 1 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 3 4 -1.0</_>
        <_>1 4 1 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 3 5 -1.0</_>
        <_>3 2 1 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 3 5 -1.0</_>
        <_>11 14 1 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 15 3 5 -1.0</_>
        <_>2 15 1 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 1 3 6 -1.0</_>
        <_>17 1 1 6 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 3 6 -1.0</_>
        <_>2 2 1 6 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 2 3 6 -1.0</_>
        <_>18 2 1 6 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 5 3 6 -1.0</_>
        <_>17 5 1 6 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 3 3 7 -1.0</_>
        <_>16 3 1 7 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 9 3 7 -1.0</_>
        <_>1 9 1 7 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 11 3 7 -1.0</_>
        <_>16 11 1 7 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 3 8 -1.0</_>
        <_>9 10 1 8 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 3 9 -1.0</_>
        <_>1 1 1 9 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 6 3 9 -1.0</_>
        <_>18 6 1 9 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 2 3 10 -1.0</_>
        <_>18 2 1 10 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 2 3 11 -1.0</_>
        <_>11 2 1 11 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 3 12 -1.0</_>
        <_>1 1 1 12 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 3 13 -1.0</_>
        <_>8 3 1 13 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 6 3 13 -1.0</_>
        <_>16 6 1 13 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 3 15 -1.0</_>
        <_>8 5 1 15 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 2 3 17 -1.0</_>
        <_>10 2 1 17 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 2 3 17 -1.0</_>
        <_>12 2 1 17 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 3 18 -1.0</_>
        <_>1 2 1 18 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 19 6 1 -1.0</_>
        <_>8 19 2 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 13 6 3 -1.0</_>
        <_>2 13 2 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 13 6 3 -1.0</_>
        <_>9 13 2 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 0 6 4 -1.0</_>
        <_>16 0 2 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 13 6 4 -1.0</_>
        <_>9 13 2 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 15 6 4 -1.0</_>
        <_>2 15 2 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 15 6 5 -1.0</_>
        <_>2 15 2 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 13 6 6 -1.0</_>
        <_>2 13 2 6 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 9 6 7 -1.0</_>
        <_>2 9 2 7 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 10 6 8 -1.0</_>
        <_>16 10 2 8 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 6 13 -1.0</_>
        <_>2 2 2 13 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 6 6 13 -1.0</_>
        <_>16 6 2 13 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 6 14 -1.0</_>
        <_>8 6 2 14 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 6 15 -1.0</_>
        <_>9 2 2 15 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 6 17 -1.0</_>
        <_>9 2 2 17 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 9 1 -1.0</_>
        <_>4 3 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 5 9 1 -1.0</_>
        <_>14 5 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 12 9 2 -1.0</_>
        <_>13 12 3 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 12 9 2 -1.0</_>
        <_>14 12 3 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 9 4 -1.0</_>
        <_>13 3 3 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 9 8 -1.0</_>
        <_>5 2 3 8 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 8 9 8 -1.0</_>
        <_>14 8 3 8 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 9 9 -1.0</_>
        <_>3 8 3 9 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 19 12 1 -1.0</_>
        <_>4 19 4 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 12 10 -1.0</_>
        <_>12 4 4 10 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 6 15 2 -1.0</_>
        <_>7 6 5 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 18 15 2 -1.0</_>
        <_>6 18 5 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 3 15 4 -1.0</_>
        <_>9 3 5 4 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 10 15 6 -1.0</_>
        <_>10 10 5 6 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 12 15 6 -1.0</_>
        <_>5 12 5 6 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 8 15 10 -1.0</_>
        <_>8 8 5 10 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 4 18 1 -1.0</_>
        <_>7 4 6 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 19 18 1 -1.0</_>
        <_>8 19 6 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 18 9 -1.0</_>
        <_>8 2 6 9 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 18 13 -1.0</_>
        <_>6 2 6 13 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 13 1 3 -1.0</_>
        <_>18 14 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 8 2 9 -1.0</_>
        <_>1 11 2 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 3 3 -1.0</_>
        <_>9 5 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 3 3 -1.0</_>
        <_>10 15 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 14 4 3 -1.0</_>
        <_>11 15 4 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 17 4 3 -1.0</_>
        <_>11 18 4 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 11 4 6 -1.0</_>
        <_>0 13 4 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 13 5 3 -1.0</_>
        <_>6 14 5 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 5 6 -1.0</_>
        <_>0 7 5 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 5 5 9 -1.0</_>
        <_>15 8 5 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 11 5 9 -1.0</_>
        <_>2 14 5 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 12 6 3 -1.0</_>
        <_>4 13 6 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 3 6 9 -1.0</_>
        <_>14 6 6 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 7 3 -1.0</_>
        <_>8 1 7 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 6 7 3 -1.0</_>
        <_>3 7 7 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 17 7 3 -1.0</_>
        <_>10 18 7 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 8 3 -1.0</_>
        <_>5 1 8 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 8 3 -1.0</_>
        <_>6 11 8 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 14 8 3 -1.0</_>
        <_>8 15 8 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 16 8 3 -1.0</_>
        <_>5 17 8 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 13 8 6 -1.0</_>
        <_>12 15 8 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 11 8 9 -1.0</_>
        <_>11 14 8 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 9 3 -1.0</_>
        <_>5 1 9 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 9 3 -1.0</_>
        <_>6 1 9 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 15 9 3 -1.0</_>
        <_>4 16 9 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 10 3 -1.0</_>
        <_>4 1 10 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 7 10 3 -1.0</_>
        <_>2 8 10 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 17 10 3 -1.0</_>
        <_>5 18 10 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 11 3 -1.0</_>
        <_>5 1 11 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 5 11 3 -1.0</_>
        <_>2 6 11 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 11 11 9 -1.0</_>
        <_>0 14 11 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 11 11 9 -1.0</_>
        <_>9 14 11 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 12 3 -1.0</_>
        <_>2 1 12 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 12 3 -1.0</_>
        <_>4 8 12 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 14 12 6 -1.0</_>
        <_>8 16 12 2 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 12 9 -1.0</_>
        <_>8 9 12 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 13 3 -1.0</_>
        <_>0 7 13 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 15 13 3 -1.0</_>
        <_>1 16 13 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 5 14 3 -1.0</_>
        <_>3 6 14 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 14 3 -1.0</_>
        <_>4 8 14 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 9 14 3 -1.0</_>
        <_>0 10 14 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 15 14 3 -1.0</_>
        <_>2 16 14 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 6 15 3 -1.0</_>
        <_>1 7 15 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 16 3 -1.0</_>
        <_>2 2 16 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 16 3 -1.0</_>
        <_>0 9 16 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 12 16 3 -1.0</_>
        <_>0 13 16 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 14 16 3 -1.0</_>
        <_>1 15 16 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 9 18 3 -1.0</_>
        <_>2 10 18 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 17 18 3 -1.0</_>
        <_>2 18 18 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 10 20 3 -1.0</_>
        <_>0 11 20 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 13 20 3 -1.0</_>
        <_>0 14 20 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 0 2 2 -1.0</_>
        <_>17 0 1 1 2.0</_>
        <_>16 1 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 2 2 -1.0</_>
        <_>1 8 1 1 2.0</_>
        <_>0 9 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 1 2 4 -1.0</_>
        <_>17 1 1 2 2.0</_>
        <_>16 3 1 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 3 2 4 -1.0</_>
        <_>18 3 1 2 2.0</_>
        <_>17 5 1 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 6 2 4 -1.0</_>
        <_>19 6 1 2 2.0</_>
        <_>18 8 1 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 16 2 4 -1.0</_>
        <_>10 16 1 2 2.0</_>
        <_>9 18 1 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 13 2 6 -1.0</_>
        <_>10 13 1 3 2.0</_>
        <_>9 16 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 4 2 16 -1.0</_>
        <_>18 4 1 8 2.0</_>
        <_>17 12 1 8 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 2 20 -1.0</_>
        <_>1 0 1 10 2.0</_>
        <_>0 10 1 10 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 4 6 -1.0</_>
        <_>4 1 2 3 2.0</_>
        <_>2 4 2 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 4 10 -1.0</_>
        <_>2 6 2 5 2.0</_>
        <_>0 11 2 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 1 4 12 -1.0</_>
        <_>18 1 2 6 2.0</_>
        <_>16 7 2 6 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 4 12 -1.0</_>
        <_>2 3 2 6 2.0</_>
        <_>0 9 2 6 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 5 6 4 -1.0</_>
        <_>5 5 3 2 2.0</_>
        <_>2 7 3 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 3 6 6 -1.0</_>
        <_>17 3 3 3 2.0</_>
        <_>14 6 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 6 10 -1.0</_>
        <_>4 2 3 5 2.0</_>
        <_>1 7 3 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 6 14 -1.0</_>
        <_>3 1 3 7 2.0</_>
        <_>0 8 3 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 4 6 14 -1.0</_>
        <_>17 4 3 7 2.0</_>
        <_>14 11 3 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 8 4 -1.0</_>
        <_>4 6 4 2 2.0</_>
        <_>0 8 4 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 4 8 6 -1.0</_>
        <_>16 4 4 3 2.0</_>
        <_>12 7 4 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 10 4 -1.0</_>
        <_>5 0 5 2 2.0</_>
        <_>0 2 5 2 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 3 10 6 -1.0</_>
        <_>14 3 5 3 2.0</_>
        <_>9 6 5 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 14 2 -1.0</_>
        <_>7 0 7 1 2.0</_>
        <_>0 1 7 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 9 16 10 -1.0</_>
        <_>10 9 8 5 2.0</_>
        <_>2 14 8 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 11 20 8 -1.0</_>
        <_>10 11 10 4 2.0</_>
        <_>0 15 10 4 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
  </features>
</cascade>
</opencv_storage>
