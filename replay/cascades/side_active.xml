<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>16</height>
  <width>40</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>0.9970883902299847</minHitRate>
    <maxFalseAlarm>0.49292809473655774</maxFalseAlarm>
    <weightTrimRate>1.</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>19</maxWeakCount>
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
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-1.541454792022705</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 56 0.000563950277864933</internalNodes>
          <leafValues>-0.39368894696235657 0.7162014842033386</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 25 -0.005178311839699745</internalNodes>
          <leafValues>0.36934369802474976 -0.6022067666053772</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 133 -0.002521367045119405</internalNodes>
          <leafValues>0.4954087436199188 -0.36341312527656555</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 46 0.02082255482673645</internalNodes>
          <leafValues>-0.4078592360019684 0.3839479088783264</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 60 0.0010724992025643587</internalNodes>
          <leafValues>-0.2672567069530487 0.5732609033584595</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 100 -0.006195293739438057</internalNodes>
          <leafValues>0.3160930275917053 -0.44705936312675476</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 106 0.09420197457075119</internalNodes>
          <leafValues>-0.24421554803848267 0.5757943391799927</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 15 0.0054293544963002205</internalNodes>
          <leafValues>-0.39424970746040344 0.41678327322006226</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 103 0.0013969064457342029</internalNodes>
          <leafValues>-0.3232029676437378 0.44417157769203186</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>11</maxWeakCount>
      <stageThreshold>-1.1280378103256226</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 56 0.0012543951161205769</internalNodes>
          <leafValues>-0.29341113567352295 0.6981182098388672</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 30 0.009229140356183052</internalNodes>
          <leafValues>-0.5151410102844238 0.33828288316726685</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 131 0.002219651360064745</internalNodes>
          <leafValues>-0.3588625490665436 0.45491865277290344</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 50 0.031554073095321655</internalNodes>
          <leafValues>-0.38026905059814453 0.44267934560775757</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 0.0016669775359332561</internalNodes>
          <leafValues>-0.25452709197998047 0.6021835207939148</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 57 0.0007252139039337635</internalNodes>
          <leafValues>-0.2754743695259094 0.6444916725158691</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 92 0.005297358613461256</internalNodes>
          <leafValues>-0.16751281917095184 0.7015716433525085</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 107 -0.010672539472579956</internalNodes>
          <leafValues>0.5912030935287476 -0.18396644294261932</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 97 -0.013299459591507912</internalNodes>
          <leafValues>0.3820626139640808 -0.3301953375339508</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 25 -0.004903717897832394</internalNodes>
          <leafValues>0.20420408248901367 -0.5561496615409851</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 90 0.002301405882462859</internalNodes>
          <leafValues>-0.17099997401237488 0.75590580701828</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>14</maxWeakCount>
      <stageThreshold>-1.448155403137207</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 49 -0.01542159728705883</internalNodes>
          <leafValues>0.42015528678894043 -0.4127376079559326</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 -0.0011725379154086113</internalNodes>
          <leafValues>0.6177076101303101 -0.28012633323669434</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 46 0.03084903582930565</internalNodes>
          <leafValues>-0.37287813425064087 0.4251466989517212</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 57 0.0010634779464453459</internalNodes>
          <leafValues>-0.22200411558151245 0.5815120339393616</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 74 -0.0032961375545710325</internalNodes>
          <leafValues>0.394965261220932 -0.31351137161254883</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 105 -0.02608094923198223</internalNodes>
          <leafValues>0.5932334661483765 -0.1922592967748642</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 88 0.019468197599053383</internalNodes>
          <leafValues>-0.24493233859539032 0.44658511877059937</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 54 0.05490854009985924</internalNodes>
          <leafValues>-0.27318572998046875 0.39731380343437195</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 29 -0.009239115752279758</internalNodes>
          <leafValues>0.23079198598861694 -0.44486576318740845</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 106 0.06199728697538376</internalNodes>
          <leafValues>-0.2816627025604248 0.39590466022491455</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 15 0.012081069871783257</internalNodes>
          <leafValues>-0.2716515362262726 0.4719740152359009</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 27 0.004604359157383442</internalNodes>
          <leafValues>-0.22472664713859558 0.4675008952617645</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 56 0.0009557101875543594</internalNodes>
          <leafValues>-0.2219548374414444 0.4577884078025818</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 0.0011313993018120527</internalNodes>
          <leafValues>0.1482991874217987 -0.8288401961326599</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>14</maxWeakCount>
      <stageThreshold>-1.252729058265686</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 41 0.00634380429983139</internalNodes>
          <leafValues>-0.4438430070877075 0.32778412103652954</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 135 -0.017591990530490875</internalNodes>
          <leafValues>0.3910501003265381 -0.3623550236225128</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 129 0.017383109778165817</internalNodes>
          <leafValues>-0.2902425229549408 0.4463180899620056</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 102 0.056087788194417953</internalNodes>
          <leafValues>-0.26009559631347656 0.5202228426933289</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 -0.0027189631946384907</internalNodes>
          <leafValues>0.46425309777259827 -0.2785964906215668</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 18 -0.0033284835517406464</internalNodes>
          <leafValues>-0.5926026701927185 0.19353395700454712</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 0.0004968941211700439</internalNodes>
          <leafValues>0.14825710654258728 -0.7592518329620361</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 77 -0.0018058177083730698</internalNodes>
          <leafValues>0.3580388128757477 -0.3573041260242462</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 126 -0.0026454420294612646</internalNodes>
          <leafValues>0.5265636444091797 -0.2167423814535141</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 -0.0027434327639639378</internalNodes>
          <leafValues>0.6731101870536804 -0.12883387506008148</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 0.0012170583941042423</internalNodes>
          <leafValues>-0.2380496710538864 0.42649155855178833</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 6 -0.0012599843321368098</internalNodes>
          <leafValues>-0.7604597806930542 0.1373625099658966</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 111 -0.03440999984741211</internalNodes>
          <leafValues>0.4551481008529663 -0.2215132713317871</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 55 0.0003487194480840117</internalNodes>
          <leafValues>-0.20516598224639893 0.4338836073875427</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>14</maxWeakCount>
      <stageThreshold>-1.501848816871643</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 38 8.17117397673428e-05</internalNodes>
          <leafValues>-0.6503925323486328 0.23399558663368225</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 0.002068523084744811</internalNodes>
          <leafValues>-0.41280263662338257 0.31144842505455017</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 20 -0.004774200730025768</internalNodes>
          <leafValues>-0.7615283727645874 0.15776720643043518</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 73 -0.004000854678452015</internalNodes>
          <leafValues>0.44380369782447815 -0.28813397884368896</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 0.011021500453352928</internalNodes>
          <leafValues>0.17733606696128845 -0.7075954675674438</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 25 -0.009700510650873184</internalNodes>
          <leafValues>0.22491800785064697 -0.4684081971645355</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 -0.003420276800170541</internalNodes>
          <leafValues>0.4464917778968811 -0.2629319727420807</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 117 0.16812238097190857</internalNodes>
          <leafValues>-0.37085026502609253 0.28877973556518555</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 15 0.017077188938856125</internalNodes>
          <leafValues>-0.20803609490394592 0.5443691611289978</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 111 -0.01727975532412529</internalNodes>
          <leafValues>0.3716895878314972 -0.25078898668289185</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 113 0.01487010158598423</internalNodes>
          <leafValues>-0.15954983234405518 0.5493462681770325</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 71 -0.005768373608589172</internalNodes>
          <leafValues>0.530521035194397 -0.17029891908168793</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 -0.0005940322880633175</internalNodes>
          <leafValues>-0.6513844132423401 0.1529812067747116</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 69 0.004477684386074543</internalNodes>
          <leafValues>-0.17246031761169434 0.5373604893684387</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>18</maxWeakCount>
      <stageThreshold>-1.4226973056793213</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 46 0.054805271327495575</internalNodes>
          <leafValues>-0.2368229478597641 0.6109912991523743</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 14 -0.0070796567015349865</internalNodes>
          <leafValues>0.34991034865379333 -0.30963942408561707</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 0.09908343851566315</internalNodes>
          <leafValues>-0.202103853225708 0.5309039354324341</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 15 0.011385816149413586</internalNodes>
          <leafValues>-0.2896104156970978 0.41473710536956787</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 21 -0.004369127098470926</internalNodes>
          <leafValues>-0.7314723134040833 0.1454840898513794</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 56 0.001461828127503395</internalNodes>
          <leafValues>-0.23115359246730804 0.48672205209732056</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 133 -0.0018743681721389294</internalNodes>
          <leafValues>0.30688390135765076 -0.31069058179855347</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 105 -0.03506559878587723</internalNodes>
          <leafValues>0.6449323892593384 -0.1325080692768097</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 47 0.017366968095302582</internalNodes>
          <leafValues>-0.3296249210834503 0.28857481479644775</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 37 -0.0095906313508749</internalNodes>
          <leafValues>0.26072657108306885 -0.33735764026641846</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 59 -0.0011241731699556112</internalNodes>
          <leafValues>0.40185868740081787 -0.19971756637096405</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 64 0.0012379250256344676</internalNodes>
          <leafValues>0.1285485476255417 -0.6520230770111084</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 8 0.0022739465348422527</internalNodes>
          <leafValues>-0.20231401920318604 0.446834921836853</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 56 -0.0018035158282145858</internalNodes>
          <leafValues>0.7972509264945984 -0.09633462876081467</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 98 -0.004957521799951792</internalNodes>
          <leafValues>0.4830208718776703 -0.16251938045024872</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 138 -0.006251825951039791</internalNodes>
          <leafValues>0.31659987568855286 -0.26541221141815186</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 0.0013752648374065757</internalNodes>
          <leafValues>0.13224610686302185 -0.6818819642066956</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 -1.3296778888616245e-05</internalNodes>
          <leafValues>0.1605125069618225 -0.46284031867980957</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>18</maxWeakCount>
      <stageThreshold>-1.492712140083313</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 40 0.010287348181009293</internalNodes>
          <leafValues>-0.3111867606639862 0.35334673523902893</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 81 -0.013575535267591476</internalNodes>
          <leafValues>0.39614570140838623 -0.27230915427207947</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 97 -0.007990318350493908</internalNodes>
          <leafValues>0.25831809639930725 -0.43171241879463196</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 130 0.005417543929070234</internalNodes>
          <leafValues>-0.2307320237159729 0.47002971172332764</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 57 0.001066634664312005</internalNodes>
          <leafValues>-0.18351757526397705 0.5109289288520813</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 72 -0.0014894759515300393</internalNodes>
          <leafValues>-0.6899579763412476 0.15335458517074585</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 72 0.0010219368850812316</internalNodes>
          <leafValues>0.15491244196891785 -0.5545527338981628</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 57 -0.001059161964803934</internalNodes>
          <leafValues>0.5834586024284363 -0.16432024538516998</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 116 0.39091986417770386</internalNodes>
          <leafValues>-0.2005542367696762 0.4224036633968353</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 36 -0.006461806129664183</internalNodes>
          <leafValues>-0.7221271991729736 0.14694640040397644</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 76 0.005179009400308132</internalNodes>
          <leafValues>-0.23354054987430573 0.43846654891967773</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 99 -0.0055233328603208065</internalNodes>
          <leafValues>0.4761731028556824 -0.18646185100078583</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 -0.027768371626734734</internalNodes>
          <leafValues>0.4744523763656616 -0.18046236038208008</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 45 -0.19593815505504608</internalNodes>
          <leafValues>0.530704140663147 -0.14689281582832336</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 102 0.06785862892866135</internalNodes>
          <leafValues>-0.18697626888751984 0.4666864573955536</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 135 -0.012701771222054958</internalNodes>
          <leafValues>0.24519622325897217 -0.3176572024822235</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 0.003109165234491229</internalNodes>
          <leafValues>-0.14999473094940186 0.48505571484565735</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 -0.0027475887909531593</internalNodes>
          <leafValues>0.617625892162323 -0.13308964669704437</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>17</maxWeakCount>
      <stageThreshold>-1.223671317100525</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 29 -0.013913825154304504</internalNodes>
          <leafValues>0.24061612784862518 -0.4274027645587921</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 77 -0.002507474273443222</internalNodes>
          <leafValues>0.34274786710739136 -0.29884982109069824</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 78 0.0032778847962617874</internalNodes>
          <leafValues>0.16690689325332642 -0.6193736791610718</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 10 0.000875221798196435</internalNodes>
          <leafValues>0.1352689117193222 -0.6270961165428162</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 106 0.08909080922603607</internalNodes>
          <leafValues>-0.24076485633850098 0.39083945751190186</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 134 0.004249692894518375</internalNodes>
          <leafValues>-0.19771605730056763 0.46397045254707336</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 10 -0.0009320384124293923</internalNodes>
          <leafValues>-0.5234137177467346 0.185265451669693</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 124 -0.0011042871046811342</internalNodes>
          <leafValues>0.40357378125190735 -0.2229565680027008</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 0.0007302905432879925</internalNodes>
          <leafValues>-0.4417664110660553 0.1976311206817627</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 56 0.001035901135765016</internalNodes>
          <leafValues>-0.22655893862247467 0.36513620615005493</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 0.0030552675016224384</internalNodes>
          <leafValues>0.1285407394170761 -0.6920172572135925</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 68 -0.00409084465354681</internalNodes>
          <leafValues>0.4863482117652893 -0.1723872572183609</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 22 0.024320155382156372</internalNodes>
          <leafValues>-0.1863267570734024 0.4137331247329712</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 48 0.08485627174377441</internalNodes>
          <leafValues>-0.28492119908332825 0.3310633599758148</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 79 -0.004397828131914139</internalNodes>
          <leafValues>0.34403151273727417 -0.20473885536193848</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 85 -0.005001239478588104</internalNodes>
          <leafValues>0.3519166111946106 -0.2332879900932312</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 86 -0.003642275230959058</internalNodes>
          <leafValues>0.25503775477409363 -0.31374305486679077</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>19</maxWeakCount>
      <stageThreshold>-1.2027889490127563</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 56 0.00040199217619374394</internalNodes>
          <leafValues>-0.34803080558776855 0.3650204837322235</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 91 0.0007801696774549782</internalNodes>
          <leafValues>-0.24500028789043427 0.5185009241104126</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 25 -0.012893023900687695</internalNodes>
          <leafValues>0.30614712834358215 -0.39313432574272156</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 73 -0.005216375924646854</internalNodes>
          <leafValues>0.5246250629425049 -0.22975099086761475</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 63 -0.0007971855811774731</internalNodes>
          <leafValues>-0.6647785305976868 0.1876230090856552</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 38 0.0020254086703062057</internalNodes>
          <leafValues>-0.518750786781311 0.1715575009584427</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 75 0.003388540120795369</internalNodes>
          <leafValues>-0.21014326810836792 0.47837162017822266</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 56 -0.0013142565730959177</internalNodes>
          <leafValues>0.7246323823928833 -0.12476569414138794</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 120 0.0006873654783703387</internalNodes>
          <leafValues>0.1919400990009308 -0.5231619477272034</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 84 0.002980802208185196</internalNodes>
          <leafValues>-0.3101690709590912 0.3127029538154602</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 15 0.01720796898007393</internalNodes>
          <leafValues>-0.23616255819797516 0.45307818055152893</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 53 -0.09931743144989014</internalNodes>
          <leafValues>0.3261615037918091 -0.26818302273750305</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 123 -0.0035580003168433905</internalNodes>
          <leafValues>0.47854721546173096 -0.18255996704101562</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 0.0026723877526819706</internalNodes>
          <leafValues>0.13971616327762604 -0.6494580507278442</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 7 -0.0011262180050835013</internalNodes>
          <leafValues>0.34176406264305115 -0.25900861620903015</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 61 -0.0008892922196537256</internalNodes>
          <leafValues>-0.733927845954895 0.13757318258285522</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 61 0.0006523854681290686</internalNodes>
          <leafValues>0.1266583502292633 -0.680926501750946</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 -0.010331375524401665</internalNodes>
          <leafValues>0.5290616750717163 -0.20703887939453125</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 103 0.00040547188837081194</internalNodes>
          <leafValues>-0.2782144248485565 0.29886743426322937</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-0.9768396019935608</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 50 0.039509862661361694</internalNodes>
          <leafValues>-0.33750516176223755 0.3986298739910126</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 94 0.001837495481595397</internalNodes>
          <leafValues>-0.2325848788022995 0.47778698801994324</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 97 -0.012951085343956947</internalNodes>
          <leafValues>0.28748783469200134 -0.3304186165332794</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 51 0.1241181269288063</internalNodes>
          <leafValues>-0.17455574870109558 0.5850715041160583</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 -0.0011270921677350998</internalNodes>
          <leafValues>0.46718329191207886 -0.22277574241161346</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 57 0.0009259064099751413</internalNodes>
          <leafValues>-0.23621095716953278 0.5301185250282288</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 35 -0.001028571743518114</internalNodes>
          <leafValues>0.6643044948577881 -0.15367622673511505</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 104 -0.025080157443881035</internalNodes>
          <leafValues>0.7936820983886719 -0.10250535607337952</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 121 0.0006784802535548806</internalNodes>
          <leafValues>0.17448195815086365 -0.5746344923973083</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 121 -0.0010927285766229033</internalNodes>
          <leafValues>-0.7481375932693481 0.12731271982192993</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 83 -0.012562337331473827</internalNodes>
          <leafValues>0.28040608763694763 -0.37215718626976013</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 -0.0012287587160244584</internalNodes>
          <leafValues>0.25951749086380005 -0.3381280303001404</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 96 0.02915668487548828</internalNodes>
          <leafValues>-0.21710625290870667 0.46197760105133057</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 93 0.0048260679468512535</internalNodes>
          <leafValues>-0.15050972998142242 0.5557888746261597</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 112 -0.009327113628387451</internalNodes>
          <leafValues>0.4583451747894287 -0.20382355153560638</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>17</maxWeakCount>
      <stageThreshold>-1.396530032157898</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 41 0.027499794960021973</internalNodes>
          <leafValues>-0.198293998837471 0.6419405341148376</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 115 -0.08134862780570984</internalNodes>
          <leafValues>0.8681921362876892 -0.1181122362613678</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 -0.0013187187723815441</internalNodes>
          <leafValues>0.5888574123382568 -0.17842982709407806</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 44 0.024982541799545288</internalNodes>
          <leafValues>-0.3149939179420471 0.3901950716972351</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 14 -0.00807205867022276</internalNodes>
          <leafValues>0.38726896047592163 -0.32161781191825867</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 0.000788651523180306</internalNodes>
          <leafValues>-0.32351648807525635 0.35840755701065063</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 42 0.01731027662754059</internalNodes>
          <leafValues>-0.1736995130777359 0.702354371547699</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 80 -0.006108895875513554</internalNodes>
          <leafValues>-0.6985138058662415 0.18710745871067047</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 16 -0.003601709147915244</internalNodes>
          <leafValues>0.4850873649120331 -0.22283615171909332</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 139 -0.031722478568553925</internalNodes>
          <leafValues>0.31938692927360535 -0.3527289628982544</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 127 0.0051876334473490715</internalNodes>
          <leafValues>-0.22066012024879456 0.5300114154815674</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 66 -0.0010911212302744389</internalNodes>
          <leafValues>0.4507696330547333 -0.2296367883682251</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 60 0.0027214675210416317</internalNodes>
          <leafValues>-0.14467526972293854 0.6885549426078796</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 0.04708235338330269</internalNodes>
          <leafValues>0.1444692760705948 -0.6629317998886108</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 -0.060491472482681274</internalNodes>
          <leafValues>-0.7027285099029541 0.12988100945949554</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 119 -0.00046145491069182754</internalNodes>
          <leafValues>0.45692601799964905 -0.2686895430088043</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 95 -0.005734322592616081</internalNodes>
          <leafValues>0.4627019464969635 -0.1825789213180542</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>17</maxWeakCount>
      <stageThreshold>-1.1047139167785645</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 43 0.005208699032664299</internalNodes>
          <leafValues>-0.5045504570007324 0.30066829919815063</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 56 0.0007889567641541362</internalNodes>
          <leafValues>-0.3095129132270813 0.4646889269351959</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 0.002066534012556076</internalNodes>
          <leafValues>-0.4201553761959076 0.3653731048107147</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 90 -0.0015420224517583847</internalNodes>
          <leafValues>0.6721078157424927 -0.2127811759710312</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 122 -0.0020130074117332697</internalNodes>
          <leafValues>0.621536374092102 -0.2091188281774521</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 28 -0.00844060443341732</internalNodes>
          <leafValues>0.6980590224266052 -0.15313439071178436</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 33 -0.00806731078773737</internalNodes>
          <leafValues>0.35730236768722534 -0.4099041223526001</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 128 -0.004075454548001289</internalNodes>
          <leafValues>-0.694365918636322 0.2232188582420349</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 60 0.0019360021688044071</internalNodes>
          <leafValues>-0.21323364973068237 0.7296673655509949</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 65 0.0017142475116997957</internalNodes>
          <leafValues>-0.18416965007781982 0.624049186706543</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 32 -0.0529564693570137</internalNodes>
          <leafValues>-0.7289634943008423 0.19352823495864868</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 101 0.00580020435154438</internalNodes>
          <leafValues>-0.21301941573619843 0.5782142877578735</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 110 -0.01134396530687809</internalNodes>
          <leafValues>0.6524521112442017 -0.1648942530155182</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 136 0.0014950450276955962</internalNodes>
          <leafValues>-0.19117958843708038 0.5464993715286255</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 70 -0.00269844988361001</internalNodes>
          <leafValues>0.5251094102859497 -0.208547443151474</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 57 0.0013726619072258472</internalNodes>
          <leafValues>-0.19608841836452484 0.6424418687820435</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 0.13337326049804688</internalNodes>
          <leafValues>-0.1622210144996643 0.6379728317260742</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-0.9923723936080933</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 137 0.006832358427345753</internalNodes>
          <leafValues>-0.3288106322288513 0.7480810284614563</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 19 0.00528700090944767</internalNodes>
          <leafValues>0.29631003737449646 -0.8140900731086731</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 8 0.003906695172190666</internalNodes>
          <leafValues>-0.2608868181705475 0.9549325704574585</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 17 0.0020666932687163353</internalNodes>
          <leafValues>-0.22686783969402313 0.7739156484603882</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 67 0.0019491096027195454</internalNodes>
          <leafValues>-0.21601960062980652 0.7469862103462219</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 121 -0.0005633945693261921</internalNodes>
          <leafValues>-0.591799259185791 0.37110865116119385</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 133 -0.002775692380964756</internalNodes>
          <leafValues>0.58702152967453 -0.36071765422821045</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 0 -0.00011838323553092778</internalNodes>
          <leafValues>-0.5391832590103149 0.3854404091835022</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 129 0.027321897447109222</internalNodes>
          <leafValues>-0.28338244557380676 0.6970198750495911</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 71 -0.006126502528786659</internalNodes>
          <leafValues>0.734758734703064 -0.23854871094226837</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>13</maxWeakCount>
      <stageThreshold>-1.0416145324707031</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 118 -0.0004973984905518591</internalNodes>
          <leafValues>-0.7671191692352295 0.21645455062389374</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 89 0.023569751530885696</internalNodes>
          <leafValues>-0.3508574366569519 0.5378029346466064</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 77 -0.0004946041153743863</internalNodes>
          <leafValues>0.40224677324295044 -0.4249378442764282</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 87 0.004940453916788101</internalNodes>
          <leafValues>0.26362550258636475 -0.6109190583229065</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 -0.004622889216989279</internalNodes>
          <leafValues>0.6033986210823059 -0.27261894941329956</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 39 -0.007018572650849819</internalNodes>
          <leafValues>0.2753332257270813 -0.5808583498001099</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 126 -0.00589179340749979</internalNodes>
          <leafValues>0.9204160571098328 -0.16280300915241241</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 72 0.0027391542680561543</internalNodes>
          <leafValues>0.1947035789489746 -0.785781979560852</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 114 -0.14725928008556366</internalNodes>
          <leafValues>0.5468377470970154 -0.25256046652793884</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 108 0.04655461758375168</internalNodes>
          <leafValues>-0.20251353085041046 0.7774605751037598</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 125 -0.0021060374565422535</internalNodes>
          <leafValues>0.5901322364807129 -0.20640452206134796</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 58 -0.00047827401431277394</internalNodes>
          <leafValues>-0.5870813727378845 0.23796840012073517</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 82 0.011552087962627411</internalNodes>
          <leafValues>-0.2503592073917389 0.591012716293335</leafValues>
        </_>
      </weakClassifiers>
    </_>
  </stages>
  <features>
    <_>
      <rects>
        <_>18 14 2 1 -1.0</_>
        <_>19 14 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 10 2 3 -1.0</_>
        <_>19 10 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>30 10 2 3 -1.0</_>
        <_>31 10 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 12 2 3 -1.0</_>
        <_>3 12 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>30 12 2 3 -1.0</_>
        <_>31 12 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 10 2 5 -1.0</_>
        <_>17 10 1 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>22 10 2 5 -1.0</_>
        <_>23 10 1 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 6 2 7 -1.0</_>
        <_>11 6 1 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>28 8 2 7 -1.0</_>
        <_>29 8 1 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 10 6 1 -1.0</_>
        <_>13 10 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>20 10 6 1 -1.0</_>
        <_>23 10 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 6 1 -1.0</_>
        <_>11 12 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 12 6 1 -1.0</_>
        <_>19 12 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>32 12 6 1 -1.0</_>
        <_>35 12 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 10 6 3 -1.0</_>
        <_>5 10 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>34 10 6 3 -1.0</_>
        <_>37 10 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>34 0 6 5 -1.0</_>
        <_>37 0 3 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 6 5 -1.0</_>
        <_>11 2 3 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 8 6 5 -1.0</_>
        <_>19 8 3 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 8 6 5 -1.0</_>
        <_>21 8 3 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 10 6 5 -1.0</_>
        <_>17 10 3 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 10 6 5 -1.0</_>
        <_>21 10 3 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>34 6 6 9 -1.0</_>
        <_>37 6 3 9 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>22 10 10 1 -1.0</_>
        <_>27 10 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 14 10 1 -1.0</_>
        <_>7 14 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 12 10 3 -1.0</_>
        <_>5 12 5 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 8 10 7 -1.0</_>
        <_>21 8 5 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 6 14 1 -1.0</_>
        <_>25 6 7 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>26 8 14 1 -1.0</_>
        <_>33 8 7 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 10 14 3 -1.0</_>
        <_>7 10 7 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>26 10 14 3 -1.0</_>
        <_>33 10 7 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 2 14 5 -1.0</_>
        <_>19 2 7 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 6 18 9 -1.0</_>
        <_>25 6 9 9 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 12 26 1 -1.0</_>
        <_>13 12 13 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 10 30 5 -1.0</_>
        <_>19 10 15 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 4 1 2 -1.0</_>
        <_>18 5 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 1 10 -1.0</_>
        <_>0 9 1 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 3 6 -1.0</_>
        <_>8 9 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 3 6 -1.0</_>
        <_>8 13 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 4 3 10 -1.0</_>
        <_>10 9 3 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>26 14 9 2 -1.0</_>
        <_>26 15 9 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 14 11 2 -1.0</_>
        <_>6 15 11 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 12 15 2 -1.0</_>
        <_>12 13 15 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>22 14 17 2 -1.0</_>
        <_>22 15 17 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 25 6 -1.0</_>
        <_>0 3 25 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 25 10 -1.0</_>
        <_>2 7 25 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 27 2 -1.0</_>
        <_>10 15 27 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 29 6 -1.0</_>
        <_>10 3 29 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 29 10 -1.0</_>
        <_>4 5 29 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 8 31 2 -1.0</_>
        <_>4 9 31 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 14 33 2 -1.0</_>
        <_>0 15 33 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 4 33 6 -1.0</_>
        <_>2 7 33 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 4 33 6 -1.0</_>
        <_>4 7 33 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 8 33 6 -1.0</_>
        <_>2 11 33 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 39 6 -1.0</_>
        <_>0 3 39 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 6 3 1 -1.0</_>
        <_>15 6 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 3 1 -1.0</_>
        <_>9 12 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>30 12 3 1 -1.0</_>
        <_>31 12 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 14 3 1 -1.0</_>
        <_>3 14 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 8 3 3 -1.0</_>
        <_>3 8 1 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 3 3 -1.0</_>
        <_>7 10 1 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>20 10 3 3 -1.0</_>
        <_>21 10 1 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>28 10 3 3 -1.0</_>
        <_>29 10 1 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 10 3 5 -1.0</_>
        <_>17 10 1 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>22 10 3 5 -1.0</_>
        <_>23 10 1 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 0 3 9 -1.0</_>
        <_>17 0 1 9 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 4 3 9 -1.0</_>
        <_>3 4 1 9 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>30 4 3 11 -1.0</_>
        <_>31 4 1 11 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 3 13 -1.0</_>
        <_>9 0 1 13 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 3 15 -1.0</_>
        <_>11 0 1 15 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>30 0 3 15 -1.0</_>
        <_>31 0 1 15 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 9 1 -1.0</_>
        <_>9 10 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 10 9 1 -1.0</_>
        <_>19 10 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>26 10 9 1 -1.0</_>
        <_>29 10 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 12 9 1 -1.0</_>
        <_>5 12 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 12 9 1 -1.0</_>
        <_>7 12 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 12 9 1 -1.0</_>
        <_>9 12 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>22 12 9 1 -1.0</_>
        <_>25 12 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 12 9 3 -1.0</_>
        <_>17 12 3 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>24 12 9 3 -1.0</_>
        <_>27 12 3 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 10 9 5 -1.0</_>
        <_>19 10 3 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>28 10 9 5 -1.0</_>
        <_>31 10 3 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>26 2 9 11 -1.0</_>
        <_>29 2 3 11 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 15 7 -1.0</_>
        <_>5 8 5 7 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 10 21 1 -1.0</_>
        <_>17 10 7 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 12 21 1 -1.0</_>
        <_>17 12 7 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 6 21 3 -1.0</_>
        <_>17 6 7 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 8 21 7 -1.0</_>
        <_>25 8 7 7 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 33 3 -1.0</_>
        <_>13 2 11 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 39 5 -1.0</_>
        <_>13 2 13 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>30 8 1 3 -1.0</_>
        <_>30 9 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>30 10 1 3 -1.0</_>
        <_>30 11 1 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 3 3 -1.0</_>
        <_>6 7 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>30 6 3 3 -1.0</_>
        <_>30 7 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 3 3 -1.0</_>
        <_>8 11 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>24 12 3 3 -1.0</_>
        <_>24 13 3 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 3 9 -1.0</_>
        <_>6 7 3 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>28 6 3 9 -1.0</_>
        <_>28 9 3 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 2 5 3 -1.0</_>
        <_>18 3 5 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 6 5 3 -1.0</_>
        <_>18 7 5 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 5 9 -1.0</_>
        <_>8 9 5 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>28 8 7 3 -1.0</_>
        <_>28 9 7 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 7 9 -1.0</_>
        <_>6 7 7 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 10 9 3 -1.0</_>
        <_>16 11 9 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>26 12 9 3 -1.0</_>
        <_>26 13 9 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 12 11 3 -1.0</_>
        <_>12 13 11 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>24 4 11 9 -1.0</_>
        <_>24 7 11 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 6 13 3 -1.0</_>
        <_>14 7 13 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 6 13 9 -1.0</_>
        <_>16 9 13 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 12 15 3 -1.0</_>
        <_>6 13 15 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 19 3 -1.0</_>
        <_>8 9 19 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 12 19 3 -1.0</_>
        <_>12 13 19 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 6 21 3 -1.0</_>
        <_>12 7 21 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 12 23 3 -1.0</_>
        <_>16 13 23 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 6 25 9 -1.0</_>
        <_>2 9 25 3 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 12 31 3 -1.0</_>
        <_>4 13 31 1 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 31 15 -1.0</_>
        <_>4 5 31 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 31 15 -1.0</_>
        <_>6 5 31 5 3.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 12 2 2 -1.0</_>
        <_>17 12 1 1 2.0</_>
        <_>16 13 1 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 8 2 6 -1.0</_>
        <_>13 8 1 3 2.0</_>
        <_>12 11 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 10 2 6 -1.0</_>
        <_>17 10 1 3 2.0</_>
        <_>16 13 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>22 10 2 6 -1.0</_>
        <_>23 10 1 3 2.0</_>
        <_>22 13 1 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 2 10 -1.0</_>
        <_>9 6 1 5 2.0</_>
        <_>8 11 1 5 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>28 0 2 14 -1.0</_>
        <_>29 0 1 7 2.0</_>
        <_>28 7 1 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>20 4 6 2 -1.0</_>
        <_>23 4 3 1 2.0</_>
        <_>20 5 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>34 8 6 2 -1.0</_>
        <_>37 8 3 1 2.0</_>
        <_>34 9 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 6 2 -1.0</_>
        <_>9 10 3 1 2.0</_>
        <_>6 11 3 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>32 4 6 6 -1.0</_>
        <_>35 4 3 3 2.0</_>
        <_>32 7 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 8 6 6 -1.0</_>
        <_>19 8 3 3 2.0</_>
        <_>16 11 3 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 6 14 -1.0</_>
        <_>3 2 3 7 2.0</_>
        <_>0 9 3 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 10 2 -1.0</_>
        <_>5 8 5 1 2.0</_>
        <_>0 9 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 10 2 -1.0</_>
        <_>13 10 5 1 2.0</_>
        <_>8 11 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 10 10 2 -1.0</_>
        <_>19 10 5 1 2.0</_>
        <_>14 11 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>22 10 10 2 -1.0</_>
        <_>27 10 5 1 2.0</_>
        <_>22 11 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 12 10 2 -1.0</_>
        <_>7 12 5 1 2.0</_>
        <_>2 13 5 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>30 6 10 6 -1.0</_>
        <_>35 6 5 3 2.0</_>
        <_>30 9 5 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>24 0 14 2 -1.0</_>
        <_>31 0 7 1 2.0</_>
        <_>24 1 7 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>26 14 14 2 -1.0</_>
        <_>33 14 7 1 2.0</_>
        <_>26 15 7 1 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 2 18 6 -1.0</_>
        <_>27 2 9 3 2.0</_>
        <_>18 5 9 3 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 0 22 14 -1.0</_>
        <_>29 0 11 7 2.0</_>
        <_>18 7 11 7 2.0</_>
      </rects>
      <tilted>0</tilted>
    </_>
  </features>
</cascade>
</opencv_storage>
